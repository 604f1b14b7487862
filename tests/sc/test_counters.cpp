// Counters.*: the rules every timing counter keeps, over every scene in scenes/ (approx; the
// demo in rtl too), read from the CSV and the Chrome trace of one run per scene:
//   - bytes are counted as they move: no interval's bandwidth is above bus_bytes x core clock;
//   - the FIFOs' interval maxima and run-wide maxima are separate, and agree;
//   - CSV time increases strictly, cumulative columns never decrease, the last row is the totals;
//   - FRAMES counts each flip at the moment its displayed buffer changes; SWAPS the commands;
//   - every thread's slices in the trace nest (Perfetto drops ones that overlap);
//   - each unit's busy + starved + blocked + memory wait is the run, and per-region busy cycles
//     and bytes add up to the run's.
// RG1_COUNTER_SCENES=scenes/a.json,... picks the scenes (default: every file in scenes/);
// RG1_COUNTER_FULL=1 also runs each at swap interval 0 and samples 5x finer (CI: lights only).
// Full run: RG1_COUNTER_FULL=1 build/tests/rg1_sc_tests --gtest_filter='Counters.*'
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rtl_model/sc/timing_counters.h"
#include "tests/sc/approx_test_util.h"
#include "traces/csv_trace.h"

namespace rg1::test {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> scene_files() {
  std::vector<std::string> v;
  if (const char* e = std::getenv("RG1_COUNTER_SCENES")) {
    std::stringstream ss(e);
    std::string s;
    while (std::getline(ss, s, ',')) v.push_back(s);
    return v;
  }
  for (const auto& f : fs::directory_iterator(fs::path(RG1_SOURCE_DIR) / "scenes"))
    if (f.path().extension() == ".json") v.push_back("scenes/" + f.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<uint64_t>> rows;
  size_t col(const std::string& n) const {
    const auto it = std::find(header.begin(), header.end(), n);
    EXPECT_NE(it, header.end()) << n;
    return static_cast<size_t>(it - header.begin());
  }
};

Csv read_csv(const std::string& path) {
  Csv c;
  std::ifstream f(path);
  std::string line, cell;
  std::getline(f, line);
  std::stringstream hs(line);
  while (std::getline(hs, cell, ',')) c.header.push_back(cell);
  while (std::getline(f, line)) {
    std::vector<uint64_t> r;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) r.push_back(std::stoull(cell));
    c.rows.push_back(r);
  }
  return c;
}

struct TracedRun {
  render::RenderResult r;
  Csv csv;
  nlohmann::json trace;
};

bool full() { return std::getenv("RG1_COUNTER_FULL") != nullptr; }

TracedRun traced_run(const scene::Scene& s, render::Fidelity fid, const std::string& tag, uint64_t interval = 2000) {
  if (full()) interval /= 5;
  render::RenderOptions o;
  const std::string base = (fs::path(testing::TempDir()) / ("rg1_counters_" + tag)).string();
  o.csv_path = base + ".csv";
  o.trace_path = base + ".json";
  o.timing.trace_interval_cycles = interval;
  TracedRun run;
  run.r = render_as(s, fid, o);
  run.csv = read_csv(o.csv_path);
  std::ifstream f(o.trace_path);
  run.trace = nlohmann::json::parse(f);
  fs::remove(o.csv_path);
  fs::remove(o.trace_path);
  return run;
}

bool is_cumulative(const std::string& name) {
  for (const sc::CounterInfo& c : sc::counter_registry())
    if (c.name == name) return c.kind == sc::CounterKind::Cumulative;
  ADD_FAILURE() << "no registry entry for column " << name;
  return false;
}

void check_run(const TracedRun& run, const std::string& what) {
  SCOPED_TRACE(what);
  const render::TimingResult& t = *run.r.timing;
  const sc::TimingSnapshot& e = t.end;
  const Csv& c = run.csv;
  ASSERT_GE(c.rows.size(), 2u);
  EXPECT_EQ(c.header.size(), c.rows.back().size());
  const size_t time = c.col("time_ps"), frames = c.col("frames");
  // Time strictly increasing; cumulative columns monotone.
  std::vector<size_t> cumulative;
  for (size_t i = 0; i < c.header.size(); ++i)
    if (is_cumulative(c.header[i])) cumulative.push_back(i);
  for (size_t i = 1; i < c.rows.size(); ++i) {
    ASSERT_GT(c.rows[i][time], c.rows[i - 1][time]) << "row " << i;
    for (size_t k : cumulative) ASSERT_GE(c.rows[i][k], c.rows[i - 1][k]) << c.header[k] << " row " << i;
  }
  // The last row is the report's totals, column by column.
  EXPECT_EQ(traces::CsvTrace::full_row(e), [&] {
    std::string s;
    for (uint64_t v : c.rows.back()) s += (s.empty() ? "" : ",") + std::to_string(v);
    return s;
  }());
  EXPECT_EQ(c.rows.back()[c.col("cycles")], t.total_cycles);

  // Bandwidth: no interval moves more than the bus can. Each client's count is floored on its
  // own, so an interval may show one byte per client more than the exact figure.
  const double peak_bytes_per_ps =
      static_cast<double>(sc::TimingConfig{}.memory.bus_bytes) * sc::TimingConfig{}.core_clock_hz * 1e-12;
  std::vector<size_t> bytes;
  for (int k = 0; k < sc::kClientCount; ++k) bytes.push_back(c.col(std::string("bytes_") + sc::client_name(k)));
  for (size_t i = 1; i < c.rows.size(); ++i) {
    uint64_t moved = 0;
    for (size_t k : bytes) moved += c.rows[i][k] - c.rows[i - 1][k];
    const double dt = static_cast<double>(c.rows[i][time] - c.rows[i - 1][time]);
    ASSERT_LE(static_cast<double>(moved), peak_bytes_per_ps * dt + sc::kClientCount) << "row " << i;
  }

  // FRAMES at each row is the flips whose buffer had changed by then; SWAPS ends at the flips.
  for (const auto& row : c.rows) {
    const uint64_t flipped = static_cast<uint64_t>(std::count_if(
        t.flips.begin(), t.flips.end(), [&](const sc::FlipRecord& f) { return f.flip_ps <= row[time]; }));
    ASSERT_EQ(row[frames], flipped) << "at " << row[time] << " ps";
  }
  EXPECT_EQ(e.frames, t.flips.size());
  EXPECT_EQ(e.swaps, t.flips.size());

  // FIFOs: the run-wide maximum is the largest interval maximum; neither exceeds the capacity.
  for (int q = 0; q < sc::kFifoCount; ++q) {
    const std::string n = std::string("fifo_") + sc::fifo_name(q);
    const size_t mx = c.col(n + "_max"), win = c.col(n + "_interval_max"), lvl = c.col(n + "_level");
    uint64_t highest = 0;
    for (const auto& row : c.rows) {
      ASSERT_LE(row[win], row[mx]) << n;
      ASSERT_LE(row[lvl], row[win]) << n;
      highest = std::max(highest, row[win]);
    }
    EXPECT_EQ(highest, e.fifo[q].max) << n;
    EXPECT_LE(e.fifo[q].max, e.fifo[q].capacity) << n;
  }

  // Units: the four states are the run (each rounded down to whole cycles on its own).
  for (int u = 0; u < sc::kUnitCount; ++u) {
    const sc::UnitTimes& x = e.unit[u];
    EXPECT_NEAR(static_cast<double>(x.busy + x.starved + x.blocked + x.mem_wait), static_cast<double>(e.cycles), 4.0)
        << sc::unit_name(u);
  }
  // Regions: every batch belongs to one, so their busy cycles and bytes add up to the run's.
  uint64_t busy[sc::kUnitCount] = {}, moved[sc::kClientCount] = {};
  for (const sc::RegionRecord& r : t.regions) {
    EXPECT_TRUE(r.done) << r.label();
    EXPECT_LE(r.begin_ps, r.end_ps) << r.label();
    for (int u = sc::kFirstStage; u < sc::kUnitCount; ++u) busy[u] += r.unit[u].busy;
    for (int k = 0; k < sc::kClientCount; ++k) moved[k] += r.mem_bytes[k];
  }
  for (int u = sc::kFirstStage; u < sc::kUnitCount; ++u)
    EXPECT_NEAR(static_cast<double>(busy[u]), static_cast<double>(e.unit[u].busy), 4.0) << sc::unit_name(u);
  for (int k : {sc::kZRead, sc::kZWrite, sc::kColorWrite, sc::kColorRead, sc::kVertex})
    EXPECT_EQ(moved[k], e.mem_bytes[k]) << sc::client_name(k);

  // Trace: counters within their bounds; each thread's slices nest or follow one another.
  std::map<int, std::vector<std::pair<double, double>>> slices;
  const double peak_mbps = peak_bytes_per_ps * 1e6;
  for (const nlohmann::json& ev : run.trace.at("traceEvents")) {
    const std::string ph = ev.at("ph");
    if (ph == "X") {
      slices[ev.at("tid").get<int>()].emplace_back(ev.at("ts").get<double>(), ev.at("ts").get<double>() + ev.at("dur").get<double>());
    } else if (ph == "C" && ev.at("name") == "bandwidth MB/s") {
      double sum = 0;
      for (const auto& [k, v] : ev.at("args").items()) sum += v.get<double>();
      // Rounding: a byte per client over the shortest interval (a vblank close to a sample).
      ASSERT_LE(sum, peak_mbps * 1.01 + 1.0) << "at " << ev.at("ts");
    }
  }
  EXPECT_FALSE(slices.empty());
  for (auto& [tid, v] : slices) {
    std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first != b.first ? a.first < b.first : a.second > b.second; });
    std::vector<double> open;  // ends of the enclosing slices
    for (const auto& [b, en] : v) {
      while (!open.empty() && open.back() <= b + 1e-6) open.pop_back();
      if (!open.empty()) {
        ASSERT_LE(en, open.back() + 1e-6) << "thread " << tid << ": slice at " << b << " overlaps its parent";
      }
      open.push_back(en);
    }
  }
}

}  // namespace

TEST(Counters, RulesHoldOnEveryScene) {
  for (const std::string& f : scene_files()) {
    scene::Scene s = scene_file(f);
    check_run(traced_run(s, render::Fidelity::Approx, "approx"), f + " approx");
    // Interval 0: flips at once, some tearing; the rules hold the same.
    if (!full() && f != "scenes/lights.json") continue;
    s.state.swap_interval = 0;
    check_run(traced_run(s, render::Fidelity::Approx, "approx0"), f + " approx swap 0");
  }
}

TEST(Counters, RulesHoldInRtl) {
  const scene::Scene s = scene_file("scenes/demo.json");
  check_run(traced_run(s, render::Fidelity::Rtl, "rtl"), "demo rtl");
}

TEST(Counters, FramesCountAtTheFlipAndSwapsAtTheCommand) {
  // Two frames at interval 1: each SWAP's work is done long before its vblank, so the swap
  // counts early and the flip at the vblank.
  const TracedRun run = traced_run(quad_scene(1, 1, 2, 1), render::Fidelity::Approx, "flip", 5000);
  const render::TimingResult& t = *run.r.timing;
  ASSERT_EQ(t.flips.size(), 2u);
  const sc::FlipRecord& first = t.flips[0];
  EXPECT_GT(first.flip_ps, first.ready_ps + 1000000);  // a real vsync wait: over 1 us
  const size_t time = run.csv.col("time_ps"), frames = run.csv.col("frames"), swaps = run.csv.col("swaps");
  bool swapped_before_flip = false;
  for (const auto& row : run.csv.rows) swapped_before_flip |= row[time] < first.flip_ps && row[swaps] == 1;
  EXPECT_TRUE(swapped_before_flip) << "SWAPS counts the command, before its flip";
  for (const auto& row : run.csv.rows) {
    if (row[time] < first.flip_ps) {
      EXPECT_EQ(row[frames], 0u) << row[time];
    } else if (row[time] < t.flips[1].flip_ps) {
      EXPECT_EQ(row[frames], 1u) << row[time];
    }
  }
  EXPECT_EQ(run.r.counters.at("frames"), 2u);
  EXPECT_EQ(run.r.counters.at("swaps"), 2u);
}

TEST(Counters, BlockedAndMemoryWaitAreSeparate) {
  // Four pixel pipes on a large quad: the Z unit and colour write finish their compute four
  // times faster and wait for memory; the units before them are held by full FIFOs.
  render::RenderOptions o;
  o.timing.pixel_pipes = 4;
  const render::RenderResult r = render_as(quad_scene(5, 3.5), render::Fidelity::Approx, o);
  const sc::TimingSnapshot& e = r.timing->end;
  EXPECT_GT(e.unit[sc::kZunit].mem_wait + e.unit[sc::kColor].mem_wait, e.cycles / 4);
  EXPECT_EQ(e.unit[sc::kRaster].mem_wait, 0u);  // the interpolator has no memory client
  EXPECT_EQ(e.unit[sc::kSetup].mem_wait, 0u);
  // Before the split all of this was "blocked": now the Z unit's blocked time is only colour
  // write holding it, far less than its wait for memory.
  EXPECT_LT(e.unit[sc::kZunit].blocked * 4, e.unit[sc::kZunit].mem_wait);
  EXPECT_EQ(r.counters.at("zunit_memwait_cycles"), static_cast<uint32_t>(e.unit[sc::kZunit].mem_wait));
  EXPECT_EQ(r.counters.at("zunit_blocked_cycles"), static_cast<uint32_t>(e.unit[sc::kZunit].blocked));
}

TEST(Counters, RegistryMatchesTheRegisterMap) {
  // Every register from CYCLES on, and FRAMES, is a registry counter; every register the
  // registry names exists.
  std::map<std::string, int> reg_of;
  for (const sc::CounterInfo& c : sc::counter_registry())
    if (!c.reg.empty()) ++reg_of[c.reg];
  for (const auto& [name, n] : reg_of) EXPECT_EQ(n, 1) << name << " named twice";
  bool timing = false;
  size_t found = 0;
  for (uint32_t i = 0; i < regs::COUNTER_COUNT; ++i) {
    const auto c = static_cast<regs::Counter>(i);
    std::string n = regs::counter_name(c);
    for (char& ch : n) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    timing = timing || c == regs::Counter::CYCLES;
    const bool in_registry = reg_of.count(n) > 0;
    if (timing || c == regs::Counter::FRAMES) {
      EXPECT_TRUE(in_registry) << n;
    }
    found += in_registry;
    uint32_t v = 0;
    EXPECT_EQ(sc::timing_counter(sc::TimingSnapshot{}, i, v), in_registry) << n;
  }
  EXPECT_EQ(found, reg_of.size()) << "the registry names a register rg1_regs.json does not have";
  // Every CSV column and trace track comes from it.
  for (const sc::CounterInfo& c : sc::counter_registry()) {
    EXPECT_FALSE(c.doc.empty()) << c.name;
    EXPECT_FALSE(c.unit.empty()) << c.name;
    if (c.kind == sc::CounterKind::Rate) {
      EXPECT_TRUE(static_cast<bool>(c.per)) << c.name;
    } else {
      EXPECT_NE(traces::CsvTrace::full_header().find(c.name), std::string::npos) << c.name;
    }
  }
}

TEST(Counters, DocsTableUpToDate) {
  std::ifstream f(std::string(RG1_SOURCE_DIR) + "/docs/timing.md");
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_NE(ss.str().find(sc::counter_docs_table()), std::string::npos)
      << "docs/timing.md's counter table differs from the registry; regenerate it with\n"
         "  build/sim/cli/rg1 counters --markdown\nand paste it under \"## Counters\"";
}

}  // namespace rg1::test
