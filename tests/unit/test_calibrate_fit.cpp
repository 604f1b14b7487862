// rg1 calibrate's fit (sim/calibrate/calibrate.h) on synthetic work counts whose truth is known.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "sim/calibrate/calibrate.h"

namespace rg1::calibrate {
namespace {

std::vector<const render::Tunable*> tunables_of(std::initializer_list<const char*> names) {
  std::vector<const render::Tunable*> t;
  for (const char* n : names) t.push_back(render::find_tunable(n));
  return t;
}

// rows for a unit whose true cost is truth[j] per work item plus a fixed part approx also has.
std::vector<Row> rows_for(const std::vector<uint32_t>& truth, const std::vector<uint32_t>& theta0, uint32_t seed,
                          int scenes) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> work(100, 100000);
  std::vector<Row> rows;
  for (int s = 0; s < scenes; ++s) {
    Row r{0, 5000, {}};
    double rtl = 5000;
    for (size_t j = 0; j < truth.size(); ++j) {
      r.work.push_back(work(rng));
      r.base += theta0[j] * r.work[j];
      rtl += truth[j] * r.work[j];
    }
    r.rtl = rtl;
    rows.push_back(r);
  }
  return rows;
}

TEST(CalibrateFit, RecoversWholeNumberCostsExactly) {
  const auto t = tunables_of({"cost_z_per_sample", "cost_z_per_span"});
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const std::vector<uint32_t> truth = {1 + seed % 3, 3 + seed % 7};
    EXPECT_EQ(fit_unit(rows_for(truth, {1, 0}, seed, 4), {1, 0}, t), truth) << "seed " << seed;
  }
}

TEST(CalibrateFit, StaysInTheTunablesRange) {
  // The RTL is cheaper than the lowest allowed per-sample cost: the fit stops at the minimum.
  const auto t = tunables_of({"cost_z_per_sample"});
  std::vector<Row> rows = {{50, 1000, {1000}}, {60, 1200, {1200}}};
  EXPECT_EQ(fit_unit(rows, {1}, t), std::vector<uint32_t>{1});
}

TEST(CalibrateFit, KeepsParametersTheScenesDoNotExercise) {
  const auto t = tunables_of({"cost_color_per_sample", "cost_color_per_span"});
  // No span work at all: the span cost cannot be measured and stays at theta0.
  std::vector<Row> rows = {{3000, 1000, {1000, 0}}, {6000, 2000, {2000, 0}}};
  EXPECT_EQ(fit_unit(rows, {1, 7}, t), (std::vector<uint32_t>{3, 7}));
}

TEST(CalibrateFit, CollinearWorkKeepsTheLastParameter) {
  const auto t = tunables_of({"cost_raster_per_triangle", "cost_raster_per_span"});
  // One span per triangle in every scene: only the sum is known; the fit moves the first.
  std::vector<Row> rows = {{9000, 6000, {1000, 1000}}, {18000, 12000, {2000, 2000}}};
  const std::vector<uint32_t> th = fit_unit(rows, {4, 2}, t);
  EXPECT_EQ(th, (std::vector<uint32_t>{7, 2}));
}

TEST(CalibrateFit, ErrorPercent) {
  EXPECT_DOUBLE_EQ(error_pct(110, 100), 10.0);
  EXPECT_DOUBLE_EQ(error_pct(90, 100), -10.0);
  EXPECT_DOUBLE_EQ(error_pct(5, 0), 0.0);
}

}  // namespace
}  // namespace rg1::calibrate
