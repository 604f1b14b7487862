// DriverValidator.*: the validating bus finds each kind of misuse, planted one at a time, names
// register, field or rule and the host time, and keeps the access from the chip; the driver's
// own streams (a whole scene, rg1 render --validate) pass it.
#include <gtest/gtest.h>

#include "driver/validator.h"
#include "platform/functional_board.h"
#include "sim/render/render.h"
#include "sim/scene/loader.h"

using namespace rg1;
using namespace rg1::regs;

namespace {

// Runs `misuse` on a fresh validated functional chip; it must be refused with `text`, and the
// chip must not have seen it (no bus error, no bad value counted).
void expect_violation(const std::function<void(driver::Mmio&)>& misuse, const std::string& text) {
  platform::FunctionalBoard board;
  driver::ValidatingMmio v(board.bus());
  try {
    misuse(v);
    ADD_FAILURE() << "not caught: " << text;
  } catch (const driver::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t="), std::string::npos) << e.what();
  }
  EXPECT_EQ(board.chip().host().bus_errors(), 0u) << text;
  EXPECT_EQ(board.chip().host().bad_values(), 0u) << text;
}

}  // namespace

TEST(DriverValidator, UnmappedAndUnalignedAddresses) {
  expect_violation([](driver::Mmio& b) { b.write32(0x0FF0, 1); }, "unmapped address 0x00000FF0");
  expect_violation([](driver::Mmio& b) { b.read32(0x7FFFFFF0); }, "read of unmapped address");
  expect_violation([](driver::Mmio& b) { b.write32(FB_SIZE + 2, 1); }, "unaligned address");
}

TEST(DriverValidator, AccessRights) {
  expect_violation([](driver::Mmio& b) { b.write32(STATUS, 0); }, "STATUS, which is read-only");
  expect_violation([](driver::Mmio& b) { b.read32(MODELVIEW + 8); }, "MODELVIEW[2], which is write-only");
  expect_violation([](driver::Mmio& b) { b.read32(COUNTER_RESET); }, "COUNTER_RESET, which is write-only");
}

TEST(DriverValidator, ReservedBitsAndEnums) {
  expect_violation([](driver::Mmio& b) { b.write32(FOG_CTRL, 0x10); }, "FOG_CTRL: reserved bits 0x00000010 set");
  expect_violation([](driver::Mmio& b) { b.write32(RENDER_CTRL, render_ctrl::CULL.put(3)); }, "field CULL = 3 is not a defined enum value");
  expect_violation([](driver::Mmio& b) { b.write32(FB_FORMAT, fb_format::AA.put(7)); }, "field AA = 7");
}

TEST(DriverValidator, RegisterRules) {
  expect_violation([](driver::Mmio& b) { b.write32(FB_SIZE, fb_size::HEIGHT.put(10)); }, "FB_SIZE: rule nonzero");
  expect_violation([](driver::Mmio& b) { b.write32(BUFFER_COUNT, 1); }, "BUFFER_COUNT: rule min:2");
  expect_violation([](driver::Mmio& b) { b.write32(JITTER_SAMPLES, 17); }, "JITTER_SAMPLES: rule max:16");
  expect_violation([](driver::Mmio& b) { b.write32(DEPTH_BASE, 32); }, "DEPTH_BASE: rule align:64");
}

// BUFFER_COUNT = N restarts the flip chain over COLOR_BASE[0..N-1] (docs/driver.md): a buffer
// of the chain never placed lies at address 0, over whatever is there.
TEST(DriverValidator, BufferCountNeedsItsColourBuffersPlaced) {
  expect_violation([](driver::Mmio& b) { b.write32(BUFFER_COUNT, 2); },
                   "BUFFER_COUNT: rule placed:COLOR_BASE: 2 needs COLOR_BASE[0..1] written first, and COLOR_BASE[0] was not");
  expect_violation([](driver::Mmio& b) {
    b.write32(COLOR_BASE, 0);
    b.write32(COLOR_BASE + 4, 0x40000);
    b.write32(BUFFER_COUNT, 2);  // double buffering: placed
    b.write32(BUFFER_COUNT, 3);  // triple, with COLOR_BASE[2] never written
  }, "COLOR_BASE[2] was not (that buffer would lie at address 0)");
  // Placed, the same writes pass, and the chip takes them (the rule is the validator's alone).
  platform::FunctionalBoard board;
  driver::ValidatingMmio v(board.bus());
  for (uint32_t i = 0; i < 3; ++i) v.write32(COLOR_BASE + 4 * i, 0x40000 * i);
  v.write32(BUFFER_COUNT, 3);
  v.write32(BUFFER_COUNT, 2);
  EXPECT_EQ(board.chip().host().bad_values(), 0u);
  // rg1 dump's view of a stream: the same rule from AccessRules.
  driver::AccessRules rules;
  EXPECT_NE(rules.check_write(BUFFER_COUNT, 3).find("rule placed:COLOR_BASE"), std::string::npos);
  for (uint32_t i = 0; i < 3; ++i) EXPECT_EQ(rules.check_write(COLOR_BASE + 4 * i, 0x40000 * i), "");
  EXPECT_EQ(rules.check_write(BUFFER_COUNT, 3), "");
}

TEST(DriverValidator, FifoOverrun) {
  // 512 entries are free at reset; the 513th write without a STATUS read could overrun.
  expect_violation([](driver::Mmio& b) {
    for (int i = 0; i < 513; ++i) b.write32(CLEAR_COLOR, static_cast<uint32_t>(i));
  }, "FIFO overrun: write to CLEAR_COLOR");
  // Reading STATUS learns the free entries again, so the same stream with a read passes.
  platform::FunctionalBoard board;
  driver::ValidatingMmio v(board.bus());
  for (int i = 0; i < 1000; ++i) {
    if (i % 500 == 0) v.read32(STATUS);
    v.write32(CLEAR_COLOR, static_cast<uint32_t>(i));
  }
  EXPECT_EQ(v.accesses(), 1002u);
}

TEST(DriverValidator, TheDriversSceneStreamPasses) {
  scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json");
  s.viewport = {160, 120};
  s.frames = 2;
  render::RenderOptions o;
  o.validate = true;
  const render::RenderResult r = render::render_scene(s, o);
  EXPECT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.bus_errors, 0u);
}
