// TraceSummary.*: `rg1 trace summary` names the unit that limits each draw on scenes built to be
// T&L-bound, fill-bound and memory-bound, from the report and from the trace alike, and its
// totals are the report's. TraceSize.*: a selection of tracks and gzip output keep it small.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/render/timing_report.h"
#include "tests/sc/approx_test_util.h"
#include "rtl_model/sc/region_stats.h"
#include "traces/region_tables.h"
#include "traces/trace_summary.h"

namespace rg1::test {

namespace {

// A small, densely tessellated sphere under eight specular spot lights: about 240 T&L cycles per
// vertex against a few samples per triangle.
scene::Scene tnl_bound() {
  std::string lights;
  for (int i = 0; i < 8; ++i)
    lights += std::string(i ? "," : "") + R"({"type": "spot", "position": [0, 3, 3], "direction": [0, -1, -1],
      "diffuse": [0.2, 0.2, 0.2], "specular": [0.3, 0.3, 0.3], "spot_falloff": 4})";
  return scene::parse_scene(R"({
    "viewport": {"width": 640, "height": 480},
    "camera": {"eye": [0, 0, 6], "target": [0, 0, 0], "fov_y_deg": 45, "near": 1, "far": 20},
    "objects": [{"mesh": {"builtin": "sphere", "segments": 48, "rings": 24}, "transform": {"scale": 0.5},
                 "material": {"diffuse": [0.8, 0.3, 0.2], "specular": [1, 1, 1], "shininess": 30}}],
    "lights": [)" + lights + R"(],
    "state": {"cull": "back", "swap_interval": 0}})",
                            "tnl_bound", "");
}

// A quad over most of the screen, unlit. Without depth the memory moves 4 bytes a sample (half a
// cycle) while the Z unit takes a sample a cycle plus its fill and drain per span (3), just ahead
// of colour write's (2) and of the interpolator's (a sample a cycle and a set-up per triangle):
// fill-bound, limited by the Z unit. With depth and four pixel
// pipes the units take a quarter cycle a sample and memory a whole one: memory-bound.
scene::Scene quad(bool depth) {
  scene::Scene s = quad_scene(5, 3.5);
  s.state.depth_test = depth;
  s.state.depth_write = depth;
  return s;
}

nlohmann::json report(const scene::Scene& s, uint32_t pipes, const std::string& trace = "") {
  render::RenderOptions o;
  o.timing.pixel_pipes = pipes;
  o.trace_path = trace;
  const render::RenderResult r = render_as(s, render::Fidelity::Approx, o);
  nlohmann::json rep;
  render::add_timing_json(rep, *r.timing);
  return rep;
}

void expect_draws_limited_by(const traces::Summary& s, const std::string& unit, double margin, const std::string& what) {
  int draws = 0;
  for (const traces::SummaryRow& r : s.regions) {
    if (r.kind != "draw") continue;
    ++draws;
    EXPECT_EQ(r.limiter, unit) << what << " " << r.label << " (next " << r.next << ", margin " << r.margin_pct << ")";
    EXPECT_GT(r.margin_pct, margin) << what << " " << r.label;
  }
  EXPECT_GT(draws, 0) << what;
}

}  // namespace

TEST(TraceSummary, NamesTheLimiterOfEachDraw) {
  struct Case {
    const char* what;
    scene::Scene s;
    uint32_t pipes;
    const char* unit;
    double margin;  // percentage points the limiter must lead by
  } cases[] = {{"T&L-bound", tnl_bound(), 1, "tnl", 20.0},
               {"fill-bound", quad(false), 1, "zunit", 0.5},
               {"memory-bound", quad(true), 4, "memory", 20.0}};
  for (const Case& c : cases) {
    const std::string trace = (std::filesystem::path(testing::TempDir()) / "rg1_summary_trace.json").string();
    const nlohmann::json rep = report(c.s, c.pipes, trace);
    expect_draws_limited_by(traces::summarize(rep), c.unit, c.margin, std::string(c.what) + " report");
    std::ifstream f(trace);
    expect_draws_limited_by(traces::summarize(nlohmann::json::parse(f)), c.unit, c.margin, std::string(c.what) + " trace");
    std::filesystem::remove(trace);
  }
}

TEST(TraceSummary, TotalsAreTheReports) {
  const std::string trace = (std::filesystem::path(testing::TempDir()) / "rg1_summary_totals.json").string();
  const nlohmann::json rep = report(scene_file("scenes/lights.json"), 1, trace);
  std::ifstream f(trace);
  for (const traces::Summary& s : {traces::summarize(rep), traces::summarize(nlohmann::json::parse(f))}) {
    const nlohmann::json j = traces::summary_json(s);
    EXPECT_EQ(j["frames"].size(), rep["per_frame"].size());
    for (const char* u : {"tnl", "setup", "raster", "zunit", "color"})
      EXPECT_NEAR(j["region_busy"][u].get<double>(), rep["units"][u]["busy"].get<double>(), 4.0) << u;
    // Every byte the pipeline moved belongs to a region (scanout and host writes to none).
    for (const char* c : {"z_read", "z_write", "color_write", "color_read", "vertex"})
      EXPECT_EQ(j["bytes"].value(c, uint64_t{0}), rep["memory_bytes"][c].get<uint64_t>()) << c;
    uint64_t frame_cycles = 0;
    for (const nlohmann::json& fr : rep["per_frame"]) frame_cycles += fr["cycles"].get<uint64_t>();
    EXPECT_LE(frame_cycles, rep["total_cycles"].get<uint64_t>());
  }
  std::filesystem::remove(trace);
}

TEST(TraceSummary, ForeignFilesAreAClearError) {
  EXPECT_THROW(traces::summarize(nlohmann::json{{"hello", 1}}), std::runtime_error);
  EXPECT_THROW(traces::diff_text(nlohmann::json::object(), nlohmann::json::object()), std::runtime_error);
}

TEST(TraceSummary, DiffPutsTheChangedUnitFirst) {
  // Four pipes cut the colour write's and the Z unit's busy cycles four-fold; T&L does not change.
  const nlohmann::json a = report(quad(true), 1), b = report(quad(true), 4);
  const std::string d = traces::diff_text(a, b);
  const size_t first = d.find('\n', d.find("(change in cycles per frame)")) + 1;
  const std::string top = d.substr(first, d.find(' ', first) - first);
  EXPECT_TRUE(top == "color" || top == "zunit") << d;
}

}  // namespace rg1::test

namespace rg1::test {

TEST(TraceSize, SelectionAndGzipShrinkTheTraceAndKeepItReadable) {
  namespace fs = std::filesystem;
  const scene::Scene s = scene_file("scenes/demo.json");
  const std::string dir = testing::TempDir();
  render::RenderOptions all, some;
  all.trace_path = dir + "rg1_size_all.json";
  all.csv_path = dir + "rg1_size_all.csv";
  some.trace_path = dir + "rg1_size_some.json.gz";
  some.csv_path = dir + "rg1_size_some.csv.gz";
  some.trace_select = "tnl,memory,bytes";
  const render::RenderResult a = render_as(s, render::Fidelity::Approx, all);
  const render::RenderResult b = render_as(s, render::Fidelity::Approx, some);
  EXPECT_EQ(a.timing->total_cycles, b.timing->total_cycles);
  EXPECT_LT(fs::file_size(some.trace_path) * 20, fs::file_size(all.trace_path));
  EXPECT_LT(fs::file_size(some.csv_path) * 5, fs::file_size(all.csv_path));
  EXPECT_FALSE(fs::exists(some.trace_path + ".part"));
  // The compressed trace holds the kept tracks and every slice.
  std::string cmd = "gzip -dc " + some.trace_path + " > " + dir + "rg1_size_some.json";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream f(dir + "rg1_size_some.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  std::set<std::string> tracks;
  int draws = 0;
  for (const nlohmann::json& e : j["traceEvents"]) {
    if (e["ph"] == "C") tracks.insert(e["name"].get<std::string>());
    if (e["ph"] == "X" && e.value("cat", "") == "draw") ++draws;
  }
  EXPECT_EQ(tracks, (std::set<std::string>{"tnl", "memory"}));
  EXPECT_EQ(draws, 3);
  for (const std::string& p : {all.trace_path, all.csv_path, some.trace_path, some.csv_path, dir + "rg1_size_some.json"})
    fs::remove(p);
}

}  // namespace rg1::test

// A region in which no unit has work of its own (a swap waiting for the pipe to drain) names no
// limiter: "-", not whichever unit sorts first at 0 %. traces::limiter_of decides it, so the
// report's JSON, the stats dump and the summary (text and JSON) all say the same.
TEST(TraceSummary, ARegionWithoutWorkNamesNoLimiter) {
  namespace sc = rg1::sc;
  namespace traces = rg1::traces;
  uint64_t busy[sc::kUnitCount] = {};
  traces::Limiter none = traces::limiter_of(busy, 0, 500);
  EXPECT_EQ(none.unit, traces::kNoUnit);
  EXPECT_EQ(none.next, traces::kNoUnit);
  EXPECT_EQ(none.pct, 0.0);
  EXPECT_EQ(none.margin_pct, 0.0);
  busy[sc::kZunit] = 7;  // one unit at work: it limits, and nothing comes next
  const traces::Limiter one = traces::limiter_of(busy, 0, 500);
  EXPECT_EQ(one.unit, sc::unit_name(sc::kZunit));
  EXPECT_EQ(one.next, traces::kNoUnit);
  const traces::Limiter two = traces::limiter_of(busy, 3, 500);
  EXPECT_EQ(two.unit, sc::unit_name(sc::kZunit));
  EXPECT_EQ(two.next, "memory");

  sc::RegionRecord draw, swap;
  draw.kind = sc::RegionKind::Draw;
  draw.index = 1;
  draw.done = true;
  draw.end_ps = 1000000;
  draw.cycles = 100;
  draw.unit[sc::kTnl].busy = 96;
  draw.mem_busy_cycles = 40;
  swap.kind = sc::RegionKind::Swap;
  swap.index = 1;
  swap.done = true;
  swap.begin_ps = 1000000;
  swap.end_ps = 2000000;
  swap.cycles = 100;
  nlohmann::json rep;
  rep["per_frame"] = nlohmann::json::array();
  rep["per_region"] = {traces::to_json(traces::region_stats(draw)), traces::to_json(traces::region_stats(swap))};
  EXPECT_EQ(rep["per_region"][0]["limiter"], "tnl");
  EXPECT_EQ(rep["per_region"][0]["next"], "memory");
  EXPECT_EQ(rep["per_region"][1]["limiter"], traces::kNoUnit);
  EXPECT_EQ(rep["per_region"][1]["next"], traces::kNoUnit);

  const traces::Summary s = traces::summarize(rep);
  const std::string text = traces::summary_text(s);
  const auto line = [&](const std::string& label) {
    const size_t at = text.find("  " + label + " ");
    EXPECT_NE(at, std::string::npos) << label;
    return text.substr(at, text.find('\n', at) - at);
  };
  EXPECT_NE(line("draw 1").find(" tnl "), std::string::npos) << line("draw 1");
  EXPECT_NE(line("draw 1").find(" memory "), std::string::npos) << line("draw 1");
  EXPECT_NE(line("swap 1").find(" - "), std::string::npos) << line("swap 1");
  for (const int u : {sc::kCp, sc::kColor}) EXPECT_EQ(line("swap 1").find(sc::unit_name(u)), std::string::npos) << line("swap 1");
  const nlohmann::json sj = traces::summary_json(s);
  EXPECT_EQ(sj["regions"][1]["limiter"], traces::kNoUnit);
  EXPECT_EQ(sj["regions"][1]["next"], traces::kNoUnit);
  const std::string stats = traces::stats_text({}, {traces::region_stats(swap)});
  EXPECT_NE(stats.find(std::string(" ") + traces::kNoUnit + "  # unit with the most own work"), std::string::npos) << stats;
}
