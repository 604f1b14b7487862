#include "sim/render/render.h"

#include <chrono>

#include "rtl_model/chip/functional_chip.h"
#include "driver/validator.h"
#include "sim/capture/capture.h"
#include "sim/render/render_approx.h"
#include "sim/render/rtl_units.h"
#include "sim/render/scene_player.h"
#include "sim/render/tunables.h"
#include "sim/render/functional_bus.h"
#include "sim/input/limits.h"
#include "sim/scene/error.h"

namespace rg1::render {

namespace {

Image capture(const chip::FunctionalChip& c) {
  Image img;
  img.rgba = c.capture_front(img.width, img.height);
  return img;
}

RenderResult render_functional(const scene::Scene& s, const RenderOptions& opt);

}  // namespace

capture::Capture capture_header(const RenderOptions& opt, const std::string& fidelity) {
  capture::Capture c;
  c.memory_bytes = opt.memory_bytes;
  c.rg1_version = capture::tool_version();
  c.fidelity = fidelity;
  c.config = config_json(opt);
  return c;
}

void read_counters(driver::Mmio& bus, RenderResult& r) {
  for (uint32_t i = 0; i < regs::COUNTER_COUNT; ++i) {
    const auto c = static_cast<regs::Counter>(i);
    r.counters[regs::counter_name(c)] = bus.read32(regs::counter(c));
  }
}

Fidelity parse_fidelity(const std::string& name) {
  if (name == "functional") return Fidelity::Functional;
  if (name == "approx") return Fidelity::Approx;
  if (name == "rtl") return Fidelity::Rtl;
  throw std::invalid_argument("unknown fidelity '" + name + "' (functional, approx, rtl)");
}

const char* fidelity_name(Fidelity f) {
  switch (f) {
    case Fidelity::Functional: return "functional";
    case Fidelity::Approx: return "approx";
    case Fidelity::Rtl: return "rtl";
  }
  return "?";
}

namespace {

// The rtl fidelity: approx with the chosen verilated units clocked in place of the C++ cores and
// their cost models, then the same scene in approx for the cost models' error.
RenderResult render_rtl(const scene::Scene& s, const RenderOptions& opt) {
  const RtlUnitSet units = make_rtl_units(opt.rtl_units);
  if (!opt.wave_path.empty()) trace_rtl_units(units, opt.wave_path);
  RenderOptions o = opt;
  o.fidelity = Fidelity::Approx;
  o.timed_units = units.pointers();
  o.rtl_units = units.names;  // the capture header names the units that ran
  o.memory_model = units.memory.get();
  RenderResult r = render_approx(s, o);
  r.rtl_units = units.names;
  RenderOptions a = opt;
  a.fidelity = Fidelity::Approx;
  a.capture_path.clear();
  a.trace_path.clear();
  a.csv_path.clear();
  a.vcd_path.clear();
  a.timed_units.clear();
  a.on_frame = {};  // the reference run is for its timing only
  a.keep_frames = false;
  a.keep_history = false;  // its totals are compared, not its frames
  a.memory_model = nullptr;
  r.approx_reference = render_approx(s, a).timing;
  return r;
}

SceneOutOfMemory explain(const scene::Scene& s, const driver::OutOfMemory& e, uint64_t board_bytes) {
  // The framebuffer is the viewport's; a mesh is where the scene defines it.
  const bool framebuffer = e.buffer.rfind("the framebuffer", 0) == 0;
  const auto* mesh = dynamic_cast<const MeshOutOfMemory*>(&e);
  std::string where;
  if (mesh && !mesh->defined_at.file.empty())
    where = scene::format_pos(mesh->defined_at) + ": error: " + mesh->defined_as + ": ";
  else
    where = (framebuffer ? scene::format_pos(s.viewport_at) : s.path) + ": error: ";
  const uint64_t mib = (e.needed_bytes + (1u << 20) - 1) >> 20;
  std::string advice;
  if (mib <= static_cast<uint64_t>(limits::kMaxMemoryMib)) {
    advice = "--memory-mib " + std::to_string(mib) + " would fit it (now " + std::to_string(board_bytes >> 20) + ")";
  } else {
    advice = "that is more than the largest board (--memory-mib " + std::to_string(limits::kMaxMemoryMib) +
             ") holds; use a smaller viewport, fewer samples (state.aa), a 16-bit format or smaller meshes";
  }
  return SceneOutOfMemory(where + e.what() + "; " + advice);
}

RenderResult render_fidelity(const scene::Scene& s, const RenderOptions& opt) {
  switch (opt.fidelity) {
    case Fidelity::Functional: return render_functional(s, opt);
    case Fidelity::Approx: return render_approx(s, opt);
    case Fidelity::Rtl: return render_rtl(s, opt);
  }
  throw std::invalid_argument("unknown fidelity");
}

}  // namespace

RenderResult render_scene(const scene::Scene& scene_in, const RenderOptions& opt) {
  scene::Scene overridden;
  const scene::Scene* s = &scene_in;
  if (opt.swap_interval) {
    if (*opt.swap_interval < 0 || *opt.swap_interval > limits::kMaxSwapInterval)
      throw std::invalid_argument("swap interval must be 0.." + std::to_string(limits::kMaxSwapInterval));
    overridden = scene_in;
    overridden.state.swap_interval = *opt.swap_interval;
    s = &overridden;
  }
  try {
    return render_fidelity(*s, opt);
  } catch (const driver::OutOfMemory& e) {
    throw explain(*s, e, opt.memory_bytes);
  }
}

namespace {

RenderResult render_functional(const scene::Scene& s, const RenderOptions& opt) {
  RenderResult r;
  const auto t0 = std::chrono::steady_clock::now();
  chip::FunctionalChip chip({opt.memory_bytes, opt.fault_color_bias_lsb, opt.vertex_cache_entries});
  FunctionalBus chip_bus(chip);
  capture::Capture cap = capture_header(opt, "functional");
  capture::Recorder recorder(chip_bus, cap);
  driver::Mmio& recorded = opt.capture_path.empty() ? static_cast<driver::Mmio&>(chip_bus) : recorder;
  driver::ValidatingMmio validator(recorded);
  driver::Mmio& bus = opt.validate ? static_cast<driver::Mmio&>(validator) : recorded;
  driver::Device dev(bus, opt.memory_bytes);
  ScenePlayer player(s, dev);
  player.upload();
  double sink_seconds = 0;
  for (int f = 0; f < s.frames; ++f) {
    player.frame(f);
    Image img = capture(chip);
    if (opt.on_frame) {
      // The sink's time (a golden comparison, a PNG) is not the render's.
      const auto s0 = std::chrono::steady_clock::now();
      opt.on_frame(f, img);
      sink_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    }
    if (opt.keep_frames || r.frames.empty()) {
      r.frames.push_back(std::move(img));
    } else {
      r.frames.back() = std::move(img);
    }
    ++r.frame_count;
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - sink_seconds;
  // The capture ends with the last frame: the counter reads below are the tool's, not the run's.
  if (!opt.capture_path.empty()) capture::write_capture(opt.capture_path, cap);
  read_counters(chip_bus, r);
  r.driver = dev.stats();
  r.bus_errors = chip.host().bus_errors();
  r.memory_used = dev.memory_used();
  return r;
}

}  // namespace

}  // namespace rg1::render
