// DriverReconfigure.* on the functional chip: a BUFFER_COUNT change on a chip that has already
// flipped. The flip chain used to keep its index, so after 3 -> 2 buffers the chip drew into
// and showed COLOR_BASE[2], which the new layout does not set (its old value is where the new
// depth buffer lies). tests/sc/test_driver_reconfigure.cpp holds the same on approx.
#include <gtest/gtest.h>

#include "platform/functional_board.h"
#include "sim/capture/capture.h"
#include "tests/common/driver_programs.h"

using namespace rg1;

TEST(DriverReconfigure, ABufferCountChangeDrawsWhatAFreshChipDrawsFunctional) {
  for (const int first : {2, 3}) {
    for (const int then : {2, 3}) {
      for (int swaps = 0; swaps <= 3; ++swaps) {
        platform::FunctionalBoard changed, once;
        test::Reconfigured got, want;
        changed.run([&](driver::Mmio& bus) { got = test::reconfigure_and_draw(bus, changed.memory_bytes(), first, swaps, then); });
        // The same frames on a chip that had `then` buffers all along.
        once.run([&](driver::Mmio& bus) { want = test::reconfigure_and_draw(bus, once.memory_bytes(), then, swaps, then); });
        SCOPED_TRACE(std::to_string(first) + " -> " + std::to_string(then) + " buffers after " + std::to_string(swaps) + " swaps");
        EXPECT_LT(got.front, static_cast<uint32_t>(then));
        test::expect_frame(got.image, swaps);
        EXPECT_EQ(got.image, want.image) << "the reconfigured chip shows another image than one configured once";
        int w = 0, h = 0;
        EXPECT_EQ(got.image, changed.chip().capture_front(w, h)) << "readback and scanout disagree";
        EXPECT_EQ(changed.chip().host().bus_errors(), 0u);
      }
    }
  }
}

TEST(DriverReconfigure, AMeshFromBeforeTheLastConfigureIsRefused) {
  platform::FunctionalBoard board;
  capture::Capture cap;
  capture::Recorder rec(board.bus(), cap);
  driver::Device dev(rec, board.memory_bytes());
  driver::FramebufferConfig fb;
  fb.width = test::kReadbackWidth;
  fb.height = test::kReadbackHeight;
  dev.configure(fb);
  const driver::MeshBuffer old = dev.upload_mesh(std::vector<float>(18, 0.0f), {0, 1, 2});
  fb.buffers = 3;  // the third colour buffer goes where the mesh was
  dev.configure(fb);
  const size_t before = cap.records.size();
  try {
    dev.draw(old);
    FAIL() << "a mesh the new layout lies over must be refused";
  } catch (const driver::DriverError& e) {
    EXPECT_NE(std::string(e.what()).find("uploaded before the last configure()"), std::string::npos) << e.what();
  }
  EXPECT_EQ(cap.records.size(), before) << "the refused draw wrote";
  const driver::MeshBuffer fresh = dev.upload_mesh(std::vector<float>(18, 0.0f), {0, 1, 2});
  EXPECT_NO_THROW(dev.draw(fresh));
  EXPECT_GT(cap.records.size(), before);
}
