// Triangle setup's RTL (rtl_model/rtl/rg1_setup.sv), verilated and stepped clock by clock in a
// plain C++ loop. The environment the RTL leaves outside (the clipper handing triangles over,
// the interpolator taking them, with their back-pressure) is modelled here. Implements
// core::SetupUnit, so it stands in for setup_fixed() (rtl_model/core/setup_if.h). Verilator's
// headers stay inside setup_rtl.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "rtl_model/core/setup_if.h"

namespace rg1::rtl {

// The unit's surroundings. Stalls are drawn from a seeded generator, so a run replays exactly.
struct SetupRtlEnv {
  // Chance per cycle, in 1/256, that the clipper has no triangle ready (in_stall) and that the
  // interpolator does not take the result (out_stall). 0: never; 256: always.
  uint32_t in_stall = 0, out_stall = 0;
  uint64_t seed = 1;
};

struct SetupRtlStats {
  uint64_t cycles = 0;  // from the first triangle offered until the unit is idle again
  uint64_t first_result = 0;  // cycle of the first result's handshake, counted from 0
};

// The unit's fixed timing (docs/rtl.md, rg1_setup.sv) with DivBitsPerCycle = 4: clocks from a
// triangle's input handshake to its result on the output port, for a triangle that gets planes
// and for one that stops at the edge stage (zero area, culled, offscreen). Back to back the
// unit takes one triangle per kSetupLatency (or kSetupCullLatency) clocks.
constexpr uint64_t kSetupLatency = 23;
constexpr uint64_t kSetupCullLatency = 2;

class SetupRtl final : public core::SetupUnit {
 public:
  // The RTL's input ranges (rg1_setup_pkg): snapped coordinates in 18-bit two's complement,
  // attribute values unsigned in 33 bits. The guard band keeps setup's inputs well inside.
  static constexpr int32_t kMaxCoord = (1 << 17) - 1;
  static constexpr int64_t kMaxValue = (int64_t{1} << 33) - 1;

  explicit SetupRtl(const SetupRtlEnv& env = {});
  ~SetupRtl() override;
  SetupRtl(const SetupRtl&) = delete;
  SetupRtl& operator=(const SetupRtl&) = delete;

  void set_env(const SetupRtlEnv& env);
  const SetupRtlEnv& env() const;

  // Streams n triangles of one state through the unit back to back and clocks it until it is
  // idle; outcome[i] and out[i] get what setup_fixed() gives (the fields it writes for that
  // outcome). Throws std::invalid_argument (before running anything) for a coordinate or value
  // outside the ranges above or a state outside its registers' fields, std::runtime_error if the
  // unit stops making progress or its results come out of order.
  SetupRtlStats run(const core::SetupState& s, const core::SetupInput* in, size_t n,
                    core::SetupOutcome* outcome, core::Triangle* out);

  // core::SetupUnit: one triangle through run().
  core::SetupOutcome setup(const core::SetupState& s, const core::SetupInput& in,
                           core::Triangle& out) override;

  uint64_t cycles() const;  // clocks since construction, reset excluded

  // Writes an FST waveform of every following cycle into `path`, time in this unit's clocks
  // (rtl_model/rtl/fst_wave.h). Throws std::runtime_error naming the path if it cannot be written.
  void trace_to(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rg1::rtl
