// Timing.TripleBuffering*: with a third buffer, drawing after a SWAP goes on while the flip
// waits for its vertical blank; with two it waits. The images are the same either way.
#include <gtest/gtest.h>

#include "tests/sc/approx_test_util.h"

namespace rg1::test {

TEST(Timing, TripleBufferingDrawsAheadOfTheFlip) {
  scene::Scene s = quad_scene(1.0, 1.0, /*frames=*/3, /*swap_interval=*/1);
  render::RenderOptions o;
  o.memory_bytes = 8u << 20;  // three 640x480 RGBA8888 buffers and Z16 need 4.3 MiB
  const render::RenderResult f = render_as(s, render::Fidelity::Functional, o);
  const render::RenderResult dbl = render_as(s, render::Fidelity::Approx, o);
  s.state.buffers = 3;
  const render::RenderResult tri = render_as(s, render::Fidelity::Approx, o);
  ASSERT_EQ(dbl.timing->flips.size(), 3u);
  ASSERT_EQ(tri.timing->flips.size(), 3u);
  // Double buffering: frame 1 cannot be ready before frame 0 has flipped.
  EXPECT_GT(dbl.timing->flips[1].ready_ps, dbl.timing->flips[0].flip_ps);
  // Triple buffering: frame 1 is drawn while frame 0's flip waits for the vblank.
  EXPECT_LT(tri.timing->flips[1].ready_ps, tri.timing->flips[0].flip_ps);
  // Flips still land on vblanks, one per interval.
  for (size_t i = 1; i < 3; ++i) EXPECT_EQ(tri.timing->flips[i].vsync, tri.timing->flips[i - 1].vsync + 1);
  ASSERT_EQ(tri.frames.size(), f.frames.size());
  for (size_t i = 0; i < f.frames.size(); ++i) {
    EXPECT_EQ(tri.frames[i], f.frames[i]) << "frame " << i;
    EXPECT_EQ(dbl.frames[i], f.frames[i]) << "frame " << i;
  }
}

}  // namespace rg1::test
