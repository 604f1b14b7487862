// The backends of render_scene() (render.cpp dispatches on the fidelity).
#pragma once

#include <functional>
#include <string>

#include "driver/device.h"
#include "rtl_model/chip/command_processor.h"
#include "sim/capture/capture.h"
#include "sim/render/render.h"

namespace rg1::render {

// The approx fidelity: the driver in a host-CPU thread, the SystemC chip, scanout frames.
RenderResult render_approx(const scene::Scene& s, const RenderOptions& opt);

// An empty capture whose header names the fidelity and every tunable of `opt`.
capture::Capture capture_header(const RenderOptions& opt, const std::string& fidelity);

// Every chip counter, read over the bus by name.
void read_counters(driver::Mmio& bus, RenderResult& r);

// A host program on the approx chip: it gets the bus (recorded when opt.capture_path is set),
// the simulated time, and the result to fill; the run then lasts until the chip is quiet, and
// the result gains the frames scanout showed, the counters and the timing.
using HostProgram = std::function<void(driver::Mmio& bus, const std::function<uint64_t()>& now_ps, RenderResult& r)>;
// `at_quiet`, when set, sees the command processor (its state registers) once the chip is quiet
// at the end of the run (rg1 replay --print-state).
using QuietInspector = std::function<void(const chip::CommandProcessor& cp)>;
RenderResult run_approx(const RenderOptions& opt, const std::string& title, uint32_t memory_bytes,
                        const HostProgram& program, const QuietInspector& at_quiet = {});

}  // namespace rg1::render
