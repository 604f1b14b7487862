// Trace: `--trace` writes Chrome/Perfetto JSON with a counter track per unit, FIFO and memory,
// and spans per frame and per draw; tracing observes and changes nothing.
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/sc/approx_test_util.h"

using namespace rg1;
using render::Fidelity;

namespace {
render::RenderOptions traced(const std::string& path, uint64_t interval) {
  render::RenderOptions opt;
  opt.trace_path = path;
  opt.timing.trace_interval_cycles = interval;
  return opt;
}
}  // namespace

TEST(Trace, IsValidJsonWithTheExpectedTracksAndSpans) {
  const std::string path = testing::TempDir() + "rg1_trace_test.json";
  const render::RenderResult r = test::render_as(test::scene_file("scenes/demo.json"), Fidelity::Approx, traced(path, 5000));
  std::ifstream f(path);
  ASSERT_TRUE(f.good());
  const nlohmann::json j = nlohmann::json::parse(f);  // throws, failing the test, when malformed
  ASSERT_TRUE(j.at("traceEvents").is_array());
  std::map<std::string, int> counters;
  std::map<std::string, double> last_ts;
  std::set<std::string> spans;
  const double end_us = r.timing->chip_seconds * 1e6;
  for (const nlohmann::json& e : j["traceEvents"]) {
    const std::string ph = e.at("ph"), name = e.at("name");
    if (ph == "C") {
      ++counters[name];
      const double ts = e.at("ts");
      EXPECT_GE(ts, last_ts[name]) << name;
      last_ts[name] = ts;
      EXPECT_LE(ts, end_us);
      if (name != "bandwidth MB/s" && name.rfind("fifo", 0) != 0)
        for (const auto& [k, v] : e.at("args").items()) {
          EXPECT_GE(v.get<double>(), 0.0) << name << "." << k;
          EXPECT_LE(v.get<double>(), 100.0) << name << "." << k;
        }
    } else if (ph == "X") {
      spans.insert(name);
      EXPECT_GE(e.at("dur").get<double>(), 0.0);
      EXPECT_LE(e.at("ts").get<double>() + e.at("dur").get<double>(), end_us + 1e-3);
    }
  }
  const int samples = static_cast<int>(r.timing->total_cycles / 5000);
  for (const char* track : {"cp", "tnl", "setup", "raster", "zunit", "color", "memory", "bandwidth MB/s", "fifo cmd",
                            "fifo tnl", "fifo setup", "fifo raster", "fifo zunit", "fifo color"}) {
    ASSERT_TRUE(counters.count(track)) << track;
    EXPECT_NEAR(counters[track], samples, 2) << track;
  }
  for (const char* span : {"frame 0", "draw 1", "draw 2", "draw 3", "vsync wait"}) EXPECT_TRUE(spans.count(span)) << span;
  EXPECT_EQ(r.timing->trace_events, j["traceEvents"].size());
  std::remove(path.c_str());
}

TEST(Trace, TracingChangesNoCycle) {
  const std::string path = testing::TempDir() + "rg1_trace_same.json";
  const scene::Scene s = test::scene_file("scenes/demo.json");
  const render::RenderResult plain = test::render_as(s, Fidelity::Approx);
  const render::RenderResult traced_run = test::render_as(s, Fidelity::Approx, traced(path, 100));
  EXPECT_EQ(plain.timing->total_cycles, traced_run.timing->total_cycles);
  EXPECT_EQ(plain.counters, traced_run.counters);
  std::remove(path.c_str());
}

TEST(Trace, AnUnwritablePathIsAClearError) {
  const scene::Scene s = test::quad_scene(1, 1);
  try {
    test::render_as(s, Fidelity::Approx, traced("/nonexistent-dir/trace.json", 1000));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/trace.json"), std::string::npos) << e.what();
  }
}
