// The fog unit's RTL (rtl_model/rtl/rg1_fog.sv), verilated and stepped clock by clock in a plain
// C++ loop. The environment the RTL leaves outside (the interpolator's bubbles, colour write's
// back-pressure) is modelled here. Implements core::FogUnit, so it stands in for the C++ core
// (rtl_model/core/fog.h). Verilator's headers stay inside fog_rtl.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "rtl_model/core/fog.h"

namespace rg1::rtl {

// One sample as the unit's input port takes it: setup's constants and the sample's plane values.
struct FogSample {
  core::FogCoeffs c;
  int64_t v = 0;  // fog plane (Vertex) or DQ plane value
  int64_t q = 0;  // Q plane value (per pixel)
};

// The unit's surroundings. Stalls are drawn from a seeded generator, so a run replays exactly.
struct FogRtlEnv {
  // Chance per cycle, in 1/256, that the interpolator has no sample ready (in_stall) and that
  // colour write does not take a result (out_stall). 0: never; 256: always.
  uint32_t in_stall = 0, out_stall = 0;
  uint64_t seed = 1;
};

struct FogRtlStats {
  uint64_t cycles = 0;  // from the first sample offered until idle again
};

class FogUnitRtl final : public core::FogUnit {
 public:
  explicit FogUnitRtl(const FogRtlEnv& env = {});
  ~FogUnitRtl() override;
  FogUnitRtl(const FogUnitRtl&) = delete;
  FogUnitRtl& operator=(const FogUnitRtl&) = delete;

  void set_env(const FogRtlEnv& env);
  const FogRtlEnv& env() const;

  // Streams n samples through the unit and clocks it until it is idle; f9[i] is sample i's
  // result. Throws std::runtime_error if the unit stops making progress or returns more or fewer
  // results than samples.
  FogRtlStats run(const FogSample* s, size_t n, uint16_t* f9);

  void process_span(const core::FogSpan& s, uint16_t* f9, core::FogSpanResult& r) override;

  uint64_t cycles() const;  // clocks since construction, reset excluded

  // Writes an FST waveform of every following cycle into `path`, time in this unit's clocks
  // (rtl_model/rtl/fst_wave.h). Throws std::runtime_error naming the path if it cannot be written.
  void trace_to(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rg1::rtl
