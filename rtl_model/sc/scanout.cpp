#include "rtl_model/sc/scanout.h"

#include <cmath>

namespace rg1::sc {

using namespace rg1::regs;

Scanout::Scanout(sc_core::sc_module_name name, ChipState& st) : sc_core::sc_module(name), st_(st) {
  const ScanoutParams& p = st.cfg.scanout;
  line_ps_ = 1e12 * p.h_total / p.pixel_clock_hz;
  frame_ps_ = line_ps_ * p.v_total;
  SC_THREAD(run);
}

void Scanout::wait_until(double t_ps) {
  const uint64_t t = static_cast<uint64_t>(std::llround(t_ps));
  const uint64_t now = now_ps();
  if (t > now) wait(sc_core::sc_time::from_value(t - now));
}

void Scanout::fetch_line(uint32_t line) {
  const chip::CommandProcessor& cp = st_.cp;
  const uint32_t size = cp.reg(FB_SIZE);
  if (line >= fb_size::HEIGHT.get(size)) return;
  const bool rgb565 = fb_format::COLOR.get(cp.reg(FB_FORMAT)) == static_cast<uint32_t>(fb_format::Color::RGB565);
  const uint32_t bytes = fb_size::WIDTH.get(size) * (rgb565 ? 2u : 4u);
  const uint32_t addr = cp.reg(COLOR_BASE + 4 * st_.displayed) + line * cp.reg(COLOR_STRIDE);
  // A line fetch interrupts the rendering clients, so each row it enters is opened afresh.
  const uint32_t row = st_.cfg.memory.row_bytes;
  const uint64_t rows = bytes == 0 ? 0 : (addr + bytes - 1) / row - addr / row + 1;
  st_.mem.request_range(kScanout, {bytes, rows}, addr, false, true);
}

void Scanout::run() {
  if (!st_.cfg.scanout.enabled) return;  // no display: no line fetches, no vblank
  const uint32_t active = st_.cfg.scanout.v_active;
  for (uint64_t frame = 0;; ++frame) {
    const double start = static_cast<double>(frame) * frame_ps_;
    for (uint32_t line = 0; line < active; ++line) {
      wait_until(start + line * line_ps_);
      st_.scan_line = line;
      fetch_line(line);
    }
    wait_until(start + active * line_ps_);
    st_.scan_line = active;
    ++st_.vsyncs;
    st_.raise(int_status::VSYNC.mask());
    st_.vblank.notify();
  }
}

}  // namespace rg1::sc
