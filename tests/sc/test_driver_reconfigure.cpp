// DriverReconfigure.* on the approx chip: a BUFFER_COUNT change on a chip that has already
// flipped draws and shows what a chip configured once does, and what the functional chip shows
// (tests/unit/test_driver_reconfigure.cpp). With triple buffering a flip may still wait for its
// vblank when the new count arrives; the command processor lets it through first.
#include <gtest/gtest.h>

#include "platform/approx_board.h"
#include "platform/functional_board.h"
#include "tests/common/driver_programs.h"

using namespace rg1;

TEST(DriverReconfigure, ABufferCountChangeDrawsWhatAFreshChipDrawsApprox) {
  for (const int first : {2, 3}) {
    for (const int then : {2, 3}) {
      for (int swaps = 1; swaps <= 2; ++swaps) {
        SCOPED_TRACE(std::to_string(first) + " -> " + std::to_string(then) + " buffers after " + std::to_string(swaps) + " swaps");
        platform::ApproxBoard changed;
        test::Reconfigured got;
        changed.run([&](driver::Mmio& bus) { got = test::reconfigure_and_draw(bus, changed.memory_bytes(), first, swaps, then); });
        platform::FunctionalBoard functional;
        test::Reconfigured want;
        functional.run([&](driver::Mmio& bus) { want = test::reconfigure_and_draw(bus, functional.memory_bytes(), then, swaps, then); });
        EXPECT_LT(got.front, static_cast<uint32_t>(then));
        test::expect_frame(got.image, swaps);
        EXPECT_EQ(got.image, want.image) << "approx after the change shows another image than a chip configured once";
        EXPECT_EQ(changed.chip().flips().size(), static_cast<size_t>(swaps + 1));
        EXPECT_EQ(changed.chip().host().bus_errors(), 0u);
      }
    }
  }
}
