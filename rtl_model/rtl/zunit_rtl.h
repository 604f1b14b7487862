// The Z unit's RTL (rtl_model/rtl/rg1_zunit.sv), verilated and stepped clock by clock in a plain
// C++ loop. The environment the RTL leaves outside — Z memory, its latency, the back-pressure of
// memory and colour write — is modelled here. Implements core::ZUnit, so it stands in for the
// C++ core (rtl_model/core/zunit_if.h). Verilator's headers stay inside zunit_rtl.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "rtl_model/core/memory.h"
#include "rtl_model/core/zunit_if.h"

namespace rg1::rtl {

// One sample as the unit's input port takes it.
struct ZSample {
  uint32_t addr = 0;  // byte address of its depth: 2-aligned for Z16, 4-aligned for Z24
  int64_t plane = 0;  // Z plane value: 16.8 or 24.8 plus 16 fraction bits (core::depth_from_plane)
  core::DepthFunc func = core::DepthFunc::LessEqual;
  bool test = true, write = true, z24 = false;
};

// The unit's surroundings. Stalls are drawn from a seeded generator, so a run replays exactly.
struct ZRtlEnv {
  uint32_t read_latency = 1;  // cycles from a read-request handshake to its response, >= 1
  // Chance per cycle, in 1/256, that the interpolator has no sample ready (in_stall), that memory
  // refuses a read request (rd_req_stall), holds back a ready response (rd_rsp_stall) or refuses
  // a write (wr_stall), and that colour write is not ready (out_stall). 0: never; 256: always.
  uint32_t in_stall = 0, rd_req_stall = 0, rd_rsp_stall = 0, wr_stall = 0, out_stall = 0;
  uint64_t seed = 1;
};

struct ZRtlStats {
  uint64_t cycles = 0;                     // from the first sample offered until idle again
  uint32_t z_failed = 0, z_writes = 0;     // increments of the RTL's own counters
  uint32_t mem_reads = 0, mem_writes = 0;  // word handshakes on the Z memory port
};

class ZUnitRtl final : public core::ZUnit {
 public:
  explicit ZUnitRtl(const ZRtlEnv& env = {});
  ~ZUnitRtl() override;
  ZUnitRtl(const ZUnitRtl&) = delete;
  ZUnitRtl& operator=(const ZUnitRtl&) = delete;

  void set_env(const ZRtlEnv& env);
  const ZRtlEnv& env() const;

  // Streams n samples through the unit and clocks it until it is idle, so `mem` then holds every
  // write. pass[i] is 1 when sample i goes on to colour write. Bytes outside `mem` read as 0 and
  // are not written. Throws std::runtime_error if the unit stops making progress.
  ZRtlStats run(const ZSample* s, size_t n, core::VideoMemory& mem, uint8_t* pass);

  bool process_span(const core::ZSpan& s, core::VideoMemory& mem, uint8_t* pass,
                    core::ZSpanResult& r) override;

  uint64_t cycles() const;  // clocks since construction, reset excluded

  // Writes an FST waveform of every following cycle into `path`, time in this unit's clocks
  // (rtl_model/rtl/fst_wave.h). Throws std::runtime_error naming the path if it cannot be written.
  void trace_to(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rg1::rtl
