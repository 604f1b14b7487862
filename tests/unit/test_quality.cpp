// Quality: the error-against-run-time table responds to what each configuration does.
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "sim/render/quality.h"
#include "sim/scene/loader.h"

using namespace rg1;

TEST(Quality, TableRanksTheConfigurations) {
  // A grey triangle with long, high-contrast edges on black: AA must lower the error.
  const scene::Scene s = scene::parse_scene(R"({"viewport": {"width": 64, "height": 48},
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}, "global_ambient": [1, 1, 1],
      "objects": [{"mesh": {"positions": [[-1.7, -1.2, 0], [1.9, -0.4, 0], [-0.3, 1.5, 0]], "indices": [0, 1, 2]},
                   "material": {"ambient": [0.5, 0.5, 0.5], "diffuse": [0, 0, 0]}}], "lights": [],
      "state": {"cull": "none", "clear_color": [0, 0, 0]}})",
                                            "q.json", "");
  render::QualityOptions o;
  o.ideal_samples_per_axis = 8;
  o.run_chip = false;  // the chip's side of the table is the approx tests' business
  const render::QualityTable t = render::quality_table(s, o);
  std::map<std::string, const render::QualityRow*> by;
  for (const auto& r : t.rows) by[r.name] = &r;
  ASSERT_TRUE(by.count("gouraud 1x z16 rgba8888"));
  const double base = by["gouraud 1x z16 rgba8888"]->golden_vs_ideal.mean_abs_error;
  EXPECT_GT(base, 0.1);
  EXPECT_LT(by["aa grid2x2"]->golden_vs_ideal.mean_abs_error, base * 0.7);
  EXPECT_LT(by["aa grid4x4"]->golden_vs_ideal.mean_abs_error, by["aa grid2x2"]->golden_vs_ideal.mean_abs_error);
  EXPECT_LT(by["aa rotated4"]->golden_vs_ideal.mean_abs_error, base * 0.7);
  EXPECT_GT(by["rgb565 plain"]->golden_vs_ideal.mean_abs_error, base);
  EXPECT_FALSE(by["phong (golden only)"]->chip_has_it);
  for (const auto& r : t.rows) EXPECT_GT(r.golden_wall_seconds, 0.0) << r.name;
}
