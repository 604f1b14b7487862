// Rtl.Fidelity*: the rtl fidelity (approx with the verilated Z unit) renders what functional
// does, and reports the Z unit's RTL cycles beside the approx cost model's.
#include <gtest/gtest.h>

#include "tests/sc/approx_test_util.h"

namespace rg1::test {

TEST(Rtl, FidelityRendersTheDemoIdentically) {
  scene::Scene s = scene_file("scenes/demo.json");
  s.viewport = {320, 240};
  render::RenderOptions o;
  o.swap_interval = 0;
  const render::RenderResult f = render_as(s, render::Fidelity::Functional, o);
  const render::RenderResult r = render_as(s, render::Fidelity::Rtl, o);
  EXPECT_EQ(f.frames.back(), r.frames.back());
  ASSERT_TRUE(r.timing);
  ASSERT_TRUE(r.approx_reference);
  const uint64_t rtl_z = r.timing->end.unit[sc::kZunit].busy, model_z = r.approx_reference->end.unit[sc::kZunit].busy;
  EXPECT_GT(rtl_z, 0u);
  // One sample per clock in both, plus the RTL's fill and drain per span: close, not equal.
  EXPECT_NE(rtl_z, model_z);
  EXPECT_NEAR(static_cast<double>(rtl_z), static_cast<double>(model_z), 0.3 * static_cast<double>(model_z));
  // Deterministic: the same cycles again.
  const render::RenderResult again = render_as(s, render::Fidelity::Rtl, o);
  EXPECT_EQ(again.timing->total_cycles, r.timing->total_cycles);
}

}  // namespace rg1::test
