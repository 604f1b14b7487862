// Scanout in its own pixel-clock domain: it reads the displayed buffer a line at a time at
// display rate (highest memory priority), and marks each vertical blank: VSYNC_COUNT,
// INT_STATUS.VSYNC and the event a waiting SWAP flips on. Times are computed from the frame
// number, never accumulated, so 60.0 Hz does not drift.
#pragma once

#include <cstdint>

#include <systemc>

#include "rtl_model/sc/chip_state.h"

namespace rg1::sc {

class Scanout : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Scanout);
  Scanout(sc_core::sc_module_name name, ChipState& st);

  double line_ps() const { return line_ps_; }
  double frame_ps() const { return frame_ps_; }

 private:
  void run();
  void wait_until(double t_ps);
  void fetch_line(uint32_t line);

  ChipState& st_;
  double line_ps_, frame_ps_;
};

}  // namespace rg1::sc
