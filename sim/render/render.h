// Rendering a scene through driver and chip in one of the fidelities, with everything a report
// needs: the frames scanout showed, the chip's counters, the driver's statistics, wall time.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "driver/device.h"
#include "sim/compare/image.h"
#include "sim/scene/scene.h"

namespace rg1::render {

enum class Fidelity { Functional, Approx, Rtl };

Fidelity parse_fidelity(const std::string& name);  // throws std::invalid_argument
const char* fidelity_name(Fidelity f);

struct RenderOptions {
  Fidelity fidelity = Fidelity::Functional;
  uint32_t memory_bytes = 4u << 20;
  int fault_color_bias_lsb = 0;  // fault injection, for tests of the error bound
  std::string capture_path;      // non-empty: record every host access into this .rg1cap file
};

struct RenderResult {
  std::vector<Image> frames;                   // what scanout showed after each swap
  std::map<std::string, uint64_t> counters;    // chip counters by name, read over the bus
  driver::DriverStats driver;
  uint32_t bus_errors = 0;
  uint32_t memory_used = 0;
  double wall_seconds = 0;                     // the render alone, no loading or comparing
};

// Throws std::runtime_error (driver errors, fidelities not built) with a message for the user.
RenderResult render_scene(const scene::Scene& s, const RenderOptions& opt);

}  // namespace rg1::render
