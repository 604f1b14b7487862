// DriverErrors.*: every invalid call throws DriverError naming the argument and its limit, and
// writes nothing (the bus sees no access from the refused call). The rules are the driver's,
// so they hold on every fidelity; these run on the functional chip through a recorder.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "platform/functional_board.h"
#include "sim/capture/capture.h"

using namespace rg1;
using namespace rg1::regs;

namespace {

class DriverErrors : public ::testing::Test {
 protected:
  DriverErrors() : rec(board.bus(), cap), dev(rec, board.memory_bytes()) {}
  void configure() {
    driver::FramebufferConfig fb;
    fb.width = 64;
    fb.height = 32;
    dev.configure(fb);
  }
  // Runs `call`, which must throw DriverError mentioning `text`, and must not touch the bus.
  void expect_refused(const std::function<void()>& call, const std::string& text) {
    const size_t before = cap.records.size();
    try {
      call();
      ADD_FAILURE() << "no error; expected one mentioning '" << text << "'";
    } catch (const driver::DriverError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
    EXPECT_EQ(cap.records.size(), before) << "a refused call reached the bus: " << text;
  }

  platform::FunctionalBoard board;
  capture::Capture cap;
  capture::Recorder rec;
  driver::Device dev;
};

const float kNaN = std::numeric_limits<float>::quiet_NaN(), kInf = std::numeric_limits<float>::infinity();

}  // namespace

TEST_F(DriverErrors, CallsBeforeConfigureAreRefused) {
  driver::MeshBuffer m;
  expect_refused([&] { dev.draw(m); }, "draw() before configure()");
  expect_refused([&] { dev.clear(true, true, 0, 0); }, "clear() before configure()");
  expect_refused([&] { dev.swap(1); }, "swap() before configure()");
  expect_refused([&] { dev.upload_mesh({}, {}); }, "upload_mesh() before configure()");
  expect_refused([&] { dev.read_front_buffer(); }, "read_front_buffer() before configure()");
}

TEST_F(DriverErrors, NonFiniteValuesAreRefusedUnlessAllowed) {
  configure();
  float mv[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, pr[16], nm[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::copy(mv, mv + 16, pr);
  mv[5] = kNaN;
  expect_refused([&] { dev.set_matrices(mv, pr, nm); }, "modelview[5] is NaN");
  mv[5] = 1;
  pr[15] = kInf;
  expect_refused([&] { dev.set_matrices(mv, pr, nm); }, "projection[15] is infinite");
  driver::Material mat;
  mat.shininess = kInf;
  expect_refused([&] { dev.set_material(mat); }, "material.shininess[0] is infinite");
  std::vector<driver::Light> lights(1);
  lights[0].direction[1] = kNaN;
  expect_refused([&] { dev.set_lights(lights); }, "lights[0].direction[1] is NaN");
  expect_refused([&] { dev.upload_mesh({0, 0, 0, 0, 0, kNaN, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1}, {0, 1, 2}); }, "vertices[5] is NaN");
  dev.set_allow_nonfinite(true);
  const size_t before = cap.records.size();
  EXPECT_NO_THROW(dev.set_matrices(mv, pr, nm));
  EXPECT_GT(cap.records.size(), before);
}

TEST_F(DriverErrors, LightCountAndTypeAreChecked) {
  configure();
  expect_refused([&] { dev.set_lights(std::vector<driver::Light>(9)); }, "lights: 9 given, the chip has 8");
  std::vector<driver::Light> lights(2);
  lights[1].type = static_cast<light_ctrl::Type>(3);
  expect_refused([&] { dev.set_lights(lights); }, "lights[1].type 3");
}

TEST_F(DriverErrors, SwapIntervalOutsideTheSpecIsRefused) {
  configure();
  expect_refused([&] { dev.swap(17); }, "swap interval 17 is outside 0..15");
  expect_refused([&] { dev.swap(-1); }, "swap interval -1 is outside 0..15");
  EXPECT_NO_THROW(dev.swap(15));
  EXPECT_NO_THROW(dev.swap(0));
}

TEST_F(DriverErrors, IndicesPastTheBuffersAreRefused) {
  configure();
  const std::vector<float> v(18, 0.0f);
  expect_refused([&] { dev.upload_mesh(v, {0, 1, 3}); }, "indices[2] = 3 is past the vertex buffer (3 vertices)");
  expect_refused([&] { dev.upload_mesh(v, {0, 1}); }, "not a multiple of 3");
  expect_refused([&] { dev.upload_mesh(std::vector<float>(17, 0.0f), {0, 1, 2}); }, "not 6 per vertex");
  const driver::MeshBuffer m = dev.upload_mesh(v, {0, 1, 2, 2, 1, 0});
  expect_refused([&] { dev.draw(m, 0, 9); }, "draw indices 0..9 are past the index buffer (6 indices)");
  expect_refused([&] { dev.draw(m, 6, 3); }, "past the index buffer");
  expect_refused([&] { dev.draw(m, 0, 4); }, "draw count 4 is not a multiple of 3");
  expect_refused([&] { dev.draw(m, 3, 3); }, "must be even for 16-bit indices");
  driver::MeshBuffer forged = m;
  forged.vb = board.memory_bytes() - 8;
  expect_refused([&] { dev.draw(forged); }, "past the board's");
  EXPECT_NO_THROW(dev.draw(m, 0, 6));
}

TEST_F(DriverErrors, BuffersThatDoNotFitChangeNothing) {
  configure();
  const uint32_t used = dev.memory_used();
  driver::FramebufferConfig big;
  big.width = 2048;
  big.height = 2048;  // two 16 MiB colour buffers on a 4 MiB board
  expect_refused([&] { dev.configure(big); }, "out of video memory: a display colour buffer needs 16777216 bytes");
  EXPECT_EQ(dev.memory_used(), used);
  EXPECT_EQ(dev.framebuffer().width, 64);
  expect_refused([&] { dev.upload_mesh(std::vector<float>(6 * 200000, 0.0f), {0, 1, 2}); }, "out of video memory: a mesh of 200000 vertices");
  EXPECT_EQ(dev.memory_used(), used);
  driver::FramebufferConfig odd;
  odd.buffers = 4;
  expect_refused([&] { dev.configure(odd); }, "buffers 4 is outside 2..3");
  odd.buffers = 2;
  odd.width = 4000;
  expect_refused([&] { dev.configure(odd); }, "outside 1..2048");
}

TEST_F(DriverErrors, StateOutsideItsRangeIsRefused) {
  configure();
  expect_refused([&] { dev.set_scissor(0, 0, 65, 32); }, "width 64");
  expect_refused([&] { dev.set_scissor(10, 0, 5, 32); }, "0 <= x0 <= x1");
  expect_refused([&] { dev.clear(false, true, 0, 0x10000); }, "clear depth value 65536 does not fit");
  driver::RasterState r;
  r.cull = static_cast<render_ctrl::Cull>(3);
  expect_refused([&] { dev.set_raster(r); }, "cull 3");
  // The low level checks the register's own rules from rg1_regs.json.
  expect_refused([&] { dev.registers().write(COLOR_BASE, 100); }, "COLOR_BASE[0]: must be a multiple of 64");
  expect_refused([&] { dev.registers().write(FOG_CTRL, 0x100); }, "are reserved");
  expect_refused([&] { dev.registers().write(STATUS, 0); }, "read-only");
  expect_refused([&] { dev.registers().read(MODELVIEW); }, "write-only");
  expect_refused([&] { dev.registers().write(0x0FF0, 0); }, "no register there");
}
