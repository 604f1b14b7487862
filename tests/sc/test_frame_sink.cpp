// The frame sink (RenderOptions::on_frame, keep_frames = false): every frame reaches the sink in
// order on the caller's stack while only the last is kept, and pausing the kernel for it changes
// neither an image nor a cycle. A sink that throws ends the run with its own exception.
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "tests/sc/approx_test_util.h"

using namespace rg1;
using render::Fidelity;

namespace {

const char* kSpin = R"({ "viewport": { "width": 48, "height": 32 },
  "objects": [ { "mesh": { "builtin": "cube" }, "transform": { "rotate_deg": [20, 30, 0], "spin_deg_per_frame": [0, 7, 0] } } ],
  "frames": 6 })";

}  // namespace

TEST(FrameSink, EveryFrameInOrderOnlyTheLastKeptTimingUnchanged) {
  const scene::Scene s = scene::parse_scene(kSpin, "spin.json", "");
  for (const Fidelity fid : {Fidelity::Functional, Fidelity::Approx}) {
    SCOPED_TRACE(render::fidelity_name(fid));
    const render::RenderResult all = test::render_as(s, fid);
    ASSERT_EQ(all.frames.size(), 6u);
    EXPECT_EQ(all.frame_count, 6u);
    render::RenderOptions opt;
    std::vector<Image> seen;
    std::vector<int> index;
    opt.keep_frames = false;
    opt.on_frame = [&](int f, const Image& img) {
      index.push_back(f);
      seen.push_back(img);
    };
    const render::RenderResult sunk = test::render_as(s, fid, opt);
    EXPECT_EQ(index, (std::vector<int>{0, 1, 2, 3, 4, 5}));
    ASSERT_EQ(seen.size(), 6u);
    for (size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], all.frames[i]) << "frame " << i;
    ASSERT_EQ(sunk.frames.size(), 1u);
    EXPECT_EQ(sunk.frames.back(), all.frames.back());
    EXPECT_EQ(sunk.frame_count, 6u);
    EXPECT_EQ(sunk.counters, all.counters);
    if (fid == Fidelity::Approx) {
      ASSERT_TRUE(sunk.timing && all.timing);
      EXPECT_EQ(sunk.timing->total_cycles, all.timing->total_cycles);  // a pause costs no time
      EXPECT_EQ(sunk.timing->flips.size(), all.timing->flips.size());
      for (size_t i = 0; i < all.timing->flips.size(); ++i) EXPECT_EQ(sunk.timing->flips[i].flip_ps, all.timing->flips[i].flip_ps);
    }
  }
}

TEST(FrameSink, ASinkThatThrowsEndsTheRunWithItsError) {
  const scene::Scene s = scene::parse_scene(kSpin, "spin.json", "");
  for (const Fidelity fid : {Fidelity::Functional, Fidelity::Approx}) {
    SCOPED_TRACE(render::fidelity_name(fid));
    render::RenderOptions opt;
    int calls = 0;
    opt.on_frame = [&](int f, const Image&) {
      ++calls;
      if (f == 2) throw std::out_of_range("sink refused frame 2");
    };
    try {
      test::render_as(s, fid, opt);
      ADD_FAILURE() << "no exception";
    } catch (const std::out_of_range& e) {
      EXPECT_STREQ(e.what(), "sink refused frame 2");
    }
    EXPECT_EQ(calls, 3);
  }
}
