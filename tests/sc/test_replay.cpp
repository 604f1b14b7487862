// Replay.*: a capture made in the approx fidelity, replayed on a fresh approx chip without the
// driver, reproduces every access's time, the image and the cycle count.
#include <filesystem>

#include <gtest/gtest.h>

#include "platform/approx_board.h"
#include "sim/capture/capture.h"
#include "tests/common/driver_programs.h"
#include "sim/render/render_approx.h"
#include "tests/sc/approx_test_util.h"
#include "tests/common/temp_path.h"

namespace rg1::test {

namespace fs = std::filesystem;

namespace {
// Every access must come at its recorded time.
capture::ReplayOptions timed() {
  capture::ReplayOptions o;
  o.check_time = true;
  return o;
}
}  // namespace

TEST(Replay, EverySceneReproducesImageAndCycles) {
  int scenes = 0;
  for (const auto& e : fs::directory_iterator(std::string(RG1_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() != ".json") continue;
    scene::Scene s = scene::load_scene(e.path().string());
    render::RenderOptions o;
    o.fidelity = render::Fidelity::Approx;
    o.swap_interval = 0;  // keeps the test short; vsync pacing has its own tests
    o.capture_path = rg1::test::temp_path("replay_test.rg1cap").string();
    const render::RenderResult r = render::render_scene(s, o);
    const capture::Capture cap = capture::read_capture(o.capture_path);
    ASSERT_GT(cap.records.back().time_ps, 0u);
    render::RenderOptions ro;
    const render::RenderResult rep = render::run_approx(
        ro, "replay", cap.memory_bytes, [&](driver::Mmio& bus, const std::function<uint64_t()>& now, render::RenderResult&) {
          capture::replay(cap, bus, timed(), now);  // throws at the first access off its time
        });
    EXPECT_EQ(rep.frames.size(), r.frames.size()) << e.path();
    EXPECT_EQ(rep.frames.back(), r.frames.back()) << e.path();
    EXPECT_EQ(rep.timing->total_cycles, r.timing->total_cycles) << e.path();
    fs::remove(o.capture_path);
    ++scenes;
  }
  EXPECT_GE(scenes, 6);
}

TEST(Replay, ATimingChangeIsReportedAtTheFirstAccessItMoves) {
  const scene::Scene s = quad_scene(1, 1);
  render::RenderOptions o;
  o.fidelity = render::Fidelity::Approx;
  o.capture_path = rg1::test::temp_path("replay_slow.rg1cap").string();
  render::render_scene(s, o);
  const capture::Capture cap = capture::read_capture(o.capture_path);
  render::RenderOptions slow;
  slow.timing.bus.read_clocks *= 2;  // a slower bus: every access after the first read moves
  try {
    render::run_approx(slow, "replay", cap.memory_bytes,
                       [&](driver::Mmio& bus, const std::function<uint64_t()>& now, render::RenderResult&) {
                         capture::replay(cap, bus, timed(), now);
                       });
    FAIL() << "a different bus must move an access";
  } catch (const capture::ReplayMismatch& m) {
    EXPECT_TRUE(m.timing);
    EXPECT_GT(m.index, 0u);
  }
  fs::remove(o.capture_path);
}

TEST(Replay, HostWaitsAreRecordedAndReplayedAtTheirTime) {
  // draw_swap_read waits for every flip before it reads back: the host sleeps on the interrupt
  // line, and the capture must hold those sleeps, or the replay's next access comes too early.
  capture::Capture cap;
  std::vector<std::vector<uint8_t>> frames;
  {
    platform::ApproxBoard board;
    board.run([&](driver::Mmio& bus) {
      capture::Recorder rec(bus, cap, [&bus] { return bus.now_ps(); });
      frames = draw_swap_read(rec, board.memory_bytes(), 2, 1);
    });
  }
  size_t waits = 0, marks = 0;
  for (const capture::Record& r : cap.records) {
    waits += r.op == capture::Op::Wait;
    marks += r.op == capture::Op::Mark;
  }
  EXPECT_GT(waits, 0u);
  EXPECT_EQ(marks, 4u);  // two draws, two frames
  platform::ApproxBoard again;
  capture::ReplayStats st;
  again.run([&](driver::Mmio& bus) {
    capture::ReplayOptions ro;
    ro.check_time = true;  // every access, and every wait's start, at its recorded time
    st = capture::replay(cap, bus, ro, [&bus] { return bus.now_ps(); });
  });
  EXPECT_EQ(st.waits, waits);
  EXPECT_EQ(st.swaps, 2u);
  EXPECT_EQ(st.bus_errors + st.bad_values, 0u);
}

}  // namespace rg1::test
