// HtmlReport.*: sim/report/html_report.h. What a browser needs of the page is checked in
// headless Chromium (tests/html); these check what the page holds: the images as PNGs that decode
// to the frames, the charting library, a chart per timeline track, the limiter marked, and text
// from the report escaped so it cannot end a script or add markup.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "rtl_model/sc/region_stats.h"
#include "rtl_model/sc/work_batch.h"
#include "sim/compare/png_io.h"
#include "sim/report/html_report.h"
#include "tests/unit/compare_test_support.h"
#include "traces/region_tables.h"

namespace rg1::report {
namespace {

std::vector<uint8_t> unbase64(const std::string& s) {
  std::vector<uint8_t> out;
  uint32_t acc = 0;
  int bits = 0;
  for (const char c : s) {
    int v = -1;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if (c >= '0' && c <= '9') v = c - '0' + 52;
    else if (c == '+') v = 62;
    else if (c == '/') v = 63;
    if (v < 0) continue;  // '=' padding
    acc = acc << 6 | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<uint8_t>(acc >> bits & 0xff));
    }
  }
  return out;
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// A report as rg1 render writes it for a timed run, with one frame and one T&L-bound draw.
nlohmann::json timed_report(const std::string& scene) {
  sc::RegionRecord r;
  r.kind = sc::RegionKind::Draw;
  r.index = 1;
  r.done = true;
  r.begin_ps = 0;
  r.end_ps = 1000000;
  r.cycles = 100;
  r.unit[sc::kTnl].busy = 96;
  r.unit[sc::kZunit].busy = 40;
  r.mem_busy_cycles = 50;
  sc::TimingSnapshot end;
  end.time_ps = end.elapsed_ps = 1000000;
  end.cycles = 100;
  end.unit[sc::kTnl].busy = 96;
  end.mem_busy_cycles = 50;
  nlohmann::json rep = {{"scene", scene}, {"fidelity", "approx"}, {"width", 3}, {"height", 2}, {"frames", 1},
                        {"total_cycles", 100}, {"chip_seconds", 1e-6}, {"clock_hz", 1e8}, {"bottleneck", "tnl"},
                        {"wall_seconds", 0.5}, {"version", "test"}};
  rep["per_frame"] = {traces::to_json(traces::frame_stats(0, sc::TimingSnapshot{}, end))};
  // And a swap in which no unit had work of its own: limiter_of names no unit for it.
  sc::RegionRecord idle;
  idle.kind = sc::RegionKind::Swap;
  idle.index = 1;
  idle.done = true;
  idle.begin_ps = 1000000;
  idle.end_ps = 1000000;
  idle.cycles = 20;
  rep["per_region"] = {traces::to_json(traces::region_stats(r)), traces::to_json(traces::region_stats(idle))};
  rep["memory_bytes"] = {{"z_read", 64}};
  return rep;
}

traces::Timeline timeline_of_two_samples() {
  std::vector<sc::TimingSnapshot> s(3);
  for (uint64_t i = 0; i < 3; ++i) {
    s[i].time_ps = s[i].elapsed_ps = i * 1000;
    s[i].cycles = i * 10;
    s[i].unit[sc::kTnl].busy = i * 10;
  }
  return traces::timeline_of(s, {"cp", "tnl", "memory", "bandwidth"});
}

TEST(HtmlReport, ImagesAreInlinedPngsOfTheFrames) {
  const Image chip = testing_support::random_image(3, 2, 1), golden = testing_support::random_image(3, 2, 2);
  const std::string page = render_page(timed_report("s.json"), {{"chip", chip}, {"golden", golden}}, {}, 400);
  const std::regex uri("data:image/png;base64,([A-Za-z0-9+/=]+)");
  std::vector<Image> found;
  testing_support::TempFile f("page.png");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), uri); it != std::sregex_iterator(); ++it) {
    testing_support::write_bytes(f.path(), unbase64((*it)[1].str()));
    found.push_back(read_png(f.path()));
  }
  ASSERT_EQ(found.size(), 2u);
  EXPECT_TRUE(found[0] == chip);
  EXPECT_TRUE(found[1] == golden);
}

TEST(HtmlReport, CarriesChartJsAndAChartPerTrack) {
  const std::string page = render_page(timed_report("s.json"), {}, timeline_of_two_samples(), 400);
  EXPECT_EQ(std::string(chartjs_version()), "3.9.1");
  EXPECT_GT(chartjs_bytes(), 100000u);
  EXPECT_NE(page.find("Chart.js v3.9.1"), std::string::npos);
  EXPECT_GT(page.size(), chartjs_bytes());
  EXPECT_EQ(count(page, "<canvas"), 5u);  // the regions' lanes, cp, tnl, memory, bandwidth
  EXPECT_NE(page.find("\"kind\":\"regions\""), std::string::npos);
  EXPECT_EQ(count(page, "\"markers\":true"), 4u);  // every track chart carries the regions' strip
  // Nothing loaded from elsewhere.
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
}

TEST(HtmlReport, LimiterIsMarkedInTheTables) {
  const std::string page = render_page(timed_report("s.json"), {}, {}, 400);
  // The draw: T&L 96 % of its 100 cycles, memory next at 50 %, margin 46 points.
  EXPECT_NE(page.find("<td class=\"lim\">96.0</td>"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"l lim\">tnl</td><td>46.0</td><td class=\"l\">memory</td>"), std::string::npos);
  EXPECT_EQ(count(page, "<td class=\"lim\">"), 2u);  // the frame's and the draw's
  // The idle swap: no cell marked, and the limiter and next columns name no unit.
  EXPECT_EQ(count(page, "<td class=\"l lim\">"), 2u);
  EXPECT_NE(page.find("<td class=\"l\">-</td><td>0.0</td><td class=\"l\">-</td>"), std::string::npos);
}

TEST(HtmlReport, TextFromTheReportIsEscaped) {
  const std::string nasty = "</script><b>x</b>\"'&";
  nlohmann::json rep = timed_report(nasty);
  rep["per_region"][0]["label"] = nasty;
  const std::string page = render_page(rep, {}, timeline_of_two_samples(), 400);
  EXPECT_EQ(page.find("<b>x"), std::string::npos);
  EXPECT_NE(page.find("&lt;/script&gt;&lt;b&gt;x&lt;/b&gt;&quot;'&amp;"), std::string::npos);
  // The error catcher, Chart.js, the chart data, the regions and the page's script: five
  // elements, five ends; the region's label is in the regions' JSON, '<' escaped.
  EXPECT_EQ(count(page, "<script"), 5u);
  EXPECT_EQ(count(page, "</script>"), 5u);
  EXPECT_NE(page.find("\"label\":\"\\u003c/script>\\u003cb>x"), std::string::npos);

  nlohmann::json points = nlohmann::json::array();
  for (int i = 0; i < 2; ++i)
    points.push_back({{"index", i}, {"scene", nasty}, {"params", {{"aa", i ? nasty : "none"}}}, {"chip_ms", 1.0 + i},
                      {"mean_abs_error", 0.5}, {"cycles", 100}, {"status", "ok"}});
  const std::string sweep = sweep_page(std::vector<nlohmann::json>(points.begin(), points.end()));
  EXPECT_EQ(sweep.find("<b>x"), std::string::npos);
  EXPECT_NE(sweep.find("aa=\\u003c/script>\\u003cb>x"), std::string::npos);  // the chart's label, in its JSON
  EXPECT_EQ(count(sweep, "</script>"), 5u);
}

TEST(HtmlReport, SweepChartsErrorAgainstFrameTimeWithTheFront) {
  std::vector<nlohmann::json> points;
  // (1 ms, 2.0), (2 ms, 1.0) on the front; (3 ms, 1.5) dominated; one failed point.
  const double xy[3][2] = {{1, 2.0}, {2, 1.0}, {3, 1.5}};
  for (int i = 0; i < 3; ++i)
    points.push_back({{"index", i}, {"scene", "s.json"}, {"params", {{"pipes", std::to_string(i + 1)}}},
                      {"chip_ms", xy[i][0]}, {"mean_abs_error", xy[i][1]}, {"cycles", 100}, {"status", "ok"},
                      {"busy_pct", {{"tnl", 90.0}, {"memory", 10.0}}}});
  points.push_back({{"index", 3}, {"scene", "s.json"}, {"params", {{"pipes", "8"}}}, {"status", "failed"}, {"error", "no"}});
  const std::string page = sweep_page(points);
  EXPECT_EQ(count(page, "<canvas"), 1u);
  EXPECT_NE(page.find("\"label\":\"Pareto front\""), std::string::npos);
  EXPECT_NE(page.find("{\"label\":\"pipes=1\",\"x\":1.0,\"y\":2.0},{\"label\":\"pipes=2\",\"x\":2.0,\"y\":1.0}"), std::string::npos);
  EXPECT_NE(page.find("\"label\":\"dominated\""), std::string::npos);
  EXPECT_EQ(count(page, "class=\"front\""), 2u);
  EXPECT_NE(page.find("failed: no"), std::string::npos);
}

}  // namespace
}  // namespace rg1::report
