// Shared by the approx tests: scenes from files and from text, renders in either fidelity,
// and a bare chip with a host program for tests that bypass the driver.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <systemc>

#include "platform/approx_board.h"
#include "rtl_model/sc/approx_chip.h"
#include "rtl_model/sc/host_cpu.h"
#include "rtl_model/sc/kernel.h"
#include "sim/render/render.h"
#include "sim/scene/loader.h"

namespace rg1::test {

inline scene::Scene scene_file(const std::string& rel) { return scene::load_scene(std::string(RG1_SOURCE_DIR) + "/" + rel); }

inline render::RenderResult render_as(const scene::Scene& s, render::Fidelity f, render::RenderOptions opt = {}) {
  opt.fidelity = f;
  return render::render_scene(s, opt);
}

// A flat, unlit quad seen straight from above by an orthographic camera: 120 px per unit, so
// a scale of (sx, 1, sz) covers 120 sx by 120 sz pixels.
inline scene::Scene quad_scene(double sx, double sz, int frames = 1, int swap_interval = 0) {
  const std::string text = R"({
    "viewport": {"width": 640, "height": 480},
    "camera": {"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 0, -1], "orthographic": true,
               "ortho_height": 4, "near": 1, "far": 10},
    "objects": [{"mesh": {"builtin": "plane", "subdivisions": 4},
                 "transform": {"scale": [)" + std::to_string(sx) + ", 1, " + std::to_string(sz) + R"(]},
                 "material": {"diffuse": [0.2, 0.6, 0.9]}}],
    "state": {"lighting": false, "cull": "none", "swap_interval": )" + std::to_string(swap_interval) + R"(},
    "frames": )" + std::to_string(frames) + "}";
  return scene::parse_scene(text, "quad_scene", "");
}

// A chip on its own kernel context and a host thread running `program` against it.
class BareChip {
 public:
  explicit BareChip(const sc::TimingConfig& cfg = {}) : cfg_(cfg) {
    sc::fresh_kernel();
    chip_ = std::make_unique<sc::ApproxChip>("chip", cfg_);
  }
  sc::ApproxChip& chip() { return *chip_; }
  void run(const sc::HostCpu::Program& program) {
    sc::HostCpu host("host", cfg_.bus, program);
    host.socket.bind(chip_->socket());
    sc_core::sc_start();
    if (host.error()) std::rethrow_exception(host.error());
  }

 private:
  sc::TimingConfig cfg_;
  std::unique_ptr<sc::ApproxChip> chip_;
};

inline uint64_t picoseconds(double seconds) { return static_cast<uint64_t>(seconds * 1e12 + 0.5); }

}  // namespace rg1::test
