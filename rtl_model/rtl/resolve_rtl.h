// The AA resolve's RTL (rtl_model/rtl/rg1_resolve.sv), verilated and stepped clock by clock in
// a plain C++ loop. The environment the RTL leaves outside (video memory, its read latency and
// back-pressure) is modelled here. Implements core::ResolveUnit, so it stands in for the C++
// core (rtl_model/core/resolve_unit.h). Verilator's headers stay inside resolve_rtl.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "rtl_model/core/memory.h"
#include "rtl_model/core/resolve_unit.h"

namespace rg1::rtl {

// The unit's surroundings. Stalls are drawn from a seeded generator, so a run replays exactly.
struct ResolveRtlEnv {
  uint32_t read_latency = 1;  // cycles from a read-request handshake to its response, >= 1
  // Chance per cycle, in 1/256, that memory refuses a read request (rd_req_stall), holds back a
  // ready response (rd_rsp_stall) or refuses a write (wr_stall). 0: never; 256: always.
  uint32_t rd_req_stall = 0, rd_rsp_stall = 0, wr_stall = 0;
  uint64_t seed = 1;
};

struct ResolveRtlStats {
  uint64_t cycles = 0;      // from the job's offer until idle again
  uint32_t pixels = 0;      // increments of the RTL's RESOLVED_PIXELS counter
  uint32_t mem_reads = 0;   // word handshakes on the read request port
  uint32_t mem_writes = 0;  // word handshakes on the write port
};

class ResolveUnitRtl final : public core::ResolveUnit {
 public:
  explicit ResolveUnitRtl(const ResolveRtlEnv& env = {});
  ~ResolveUnitRtl() override;
  ResolveUnitRtl(const ResolveUnitRtl&) = delete;
  ResolveUnitRtl& operator=(const ResolveUnitRtl&) = delete;

  void set_env(const ResolveRtlEnv& env);
  const ResolveRtlEnv& env() const;

  // Runs one job and clocks the unit until it is idle, so `mem` then holds every pixel. The job
  // must be one resolve_job_error() accepts (resolve() checks; run() is for tests that did).
  // Throws std::runtime_error if the unit stops making progress.
  ResolveRtlStats run(const core::ResolveJob& j, core::VideoMemory& mem);

  // The frame through run(), after the core's checks; false, and nothing touched, where the
  // core refuses.
  bool resolve(const core::ResolveJob& j, core::VideoMemory& mem, core::ResolveResult& r) override;

  uint64_t cycles() const;  // clocks since construction, reset excluded

  // Writes an FST waveform of every following cycle into `path`, time in this unit's clocks
  // (rtl_model/rtl/fst_wave.h). Throws std::runtime_error naming the path if it cannot be written.
  void trace_to(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rg1::rtl
