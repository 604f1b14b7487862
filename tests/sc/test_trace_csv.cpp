// Trace.Csv*: the CSV trace has one column per counter, time increasing row by row, counters
// never decreasing, and a last row equal to the run's reported totals.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/sc/approx_test_util.h"
#include "traces/csv_trace.h"
#include "tests/common/temp_path.h"

namespace rg1::test {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}
}  // namespace

TEST(Trace, CsvRowsAreCumulativeAndEndAtTheTotals) {
  scene::Scene s = quad_scene(1.0, 1.0, /*frames=*/2, /*swap_interval=*/1);
  render::RenderOptions o;
  o.csv_path = rg1::test::temp_path("trace_test.csv").string();
  o.timing.trace_interval_cycles = 5000;
  const render::RenderResult r = render_as(s, render::Fidelity::Approx, o);
  std::ifstream f(o.csv_path);
  std::string line;
  ASSERT_TRUE(std::getline(f, line));
  const std::vector<std::string> header = split(line);
  EXPECT_EQ(line, traces::CsvTrace::full_header());
  size_t cycles_col = 0, zbusy_col = 0, frames_col = 0;
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "cycles") cycles_col = i;
    if (header[i] == "zunit_busy") zbusy_col = i;
    if (header[i] == "frames") frames_col = i;
  }
  ASSERT_GT(zbusy_col, 0u);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(f, line)) rows.push_back(split(line));
  ASSERT_GT(rows.size(), 100u);  // 2 frames at 60 Hz, a sample every 5000 cycles and at each vblank
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), header.size());
    EXPECT_GT(std::stoull(rows[i][0]), std::stoull(rows[i - 1][0])) << "row " << i;
    EXPECT_GE(std::stoull(rows[i][zbusy_col]), std::stoull(rows[i - 1][zbusy_col])) << "row " << i;
  }
  EXPECT_EQ(std::stoull(rows.back()[cycles_col]), r.timing->total_cycles);
  EXPECT_EQ(std::stoull(rows.back()[zbusy_col]), r.timing->end.unit[sc::kZunit].busy);
  EXPECT_EQ(std::stoul(rows.back()[frames_col]), 2u);
  std::filesystem::remove(o.csv_path);
}

}  // namespace rg1::test
