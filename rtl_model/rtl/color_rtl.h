// The colour write unit's RTL (rtl_model/rtl/rg1_color.sv), verilated and stepped clock by clock
// in a plain C++ loop. The environment the RTL leaves outside (colour memory and its
// back-pressure, the interpolator's bubbles) is modelled here. Implements core::ColorUnit, so it
// stands in for the C++ core (rtl_model/core/color_unit.h). Verilator's headers stay inside
// color_rtl.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "rtl_model/core/color_unit.h"
#include "rtl_model/core/memory.h"

namespace rg1::rtl {

// One sample as the unit's input port takes it.
struct ColorSample {
  uint32_t addr = 0;     // byte address of its colour: 4-aligned for RGBA8888, 2-aligned for RGB565
  uint32_t rgb = 0;      // R | G << 8 | B << 16, 8 bits each (bits 31:24 ignored)
  uint32_t fog = 0;      // fog amount f9 on 0..256; above 256 is taken as 256
  uint32_t fog_rgb = 0;  // FOG_COLOR's R | G << 8 | B << 16
  int bias = 0;          // fault-injection bias; saturated to -255..255 (same result)
  bool rgb565 = false, dither = false;
  uint8_t x = 0, y = 0;  // pixel x & 3, y & 3 (the dither index; higher bits ignored)
};

// The unit's surroundings. Stalls are drawn from a seeded generator, so a run replays exactly.
struct ColorRtlEnv {
  // Chance per cycle, in 1/256, that the interpolator has no sample ready (in_stall) and that
  // memory refuses a write (wr_stall). 0: never; 256: always.
  uint32_t in_stall = 0, wr_stall = 0;
  uint64_t seed = 1;
};

struct ColorRtlStats {
  uint64_t cycles = 0;      // from the first sample offered until idle again
  uint32_t written = 0;     // increments of the RTL's SAMPLES_WRITTEN counter
  uint32_t mem_writes = 0;  // word handshakes on the colour memory port
};

class ColorUnitRtl final : public core::ColorUnit {
 public:
  explicit ColorUnitRtl(const ColorRtlEnv& env = {});
  ~ColorUnitRtl() override;
  ColorUnitRtl(const ColorUnitRtl&) = delete;
  ColorUnitRtl& operator=(const ColorUnitRtl&) = delete;

  void set_env(const ColorRtlEnv& env);
  const ColorRtlEnv& env() const;

  // Streams n samples through the unit and clocks it until it is idle, so `mem` then holds every
  // write. Bytes outside `mem` are not written. Throws std::runtime_error if the unit stops
  // making progress.
  ColorRtlStats run(const ColorSample* s, size_t n, core::VideoMemory& mem);

  // The span's passing samples through run(); a span with none costs no cycle.
  bool process_span(const core::ColorSpan& s, core::VideoMemory& mem, core::ColorSpanResult& r) override;

  uint64_t cycles() const;  // clocks since construction, reset excluded

  // Writes an FST waveform of every following cycle into `path`, time in this unit's clocks
  // (rtl_model/rtl/fst_wave.h). Throws std::runtime_error naming the path if it cannot be written.
  void trace_to(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rg1::rtl
