// The backends of render_scene() (render.cpp dispatches on the fidelity).
#pragma once

#include "driver/device.h"
#include "sim/render/render.h"

namespace rg1::render {

// The approx fidelity: the driver in a host-CPU thread, the SystemC chip, scanout frames.
RenderResult render_approx(const scene::Scene& s, const RenderOptions& opt);

// Every chip counter, read over the bus by name.
void read_counters(driver::Device& dev, RenderResult& r);

}  // namespace rg1::render
