// The SDRAM controller's RTL (rtl_model/rtl/rg1_memctl.sv), verilated with its default
// parameters and stepped clock by clock in a plain C++ loop. Implements mem::MemCtlModel, so it
// stands wherever the C++ reference (mem::SdramController) does: mem::drive() plays traffic
// through it, mem::Lockstep checks it against the reference. Verilator's headers stay in
// memctl_rtl.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "rtl_model/mem/memctl_if.h"

namespace rg1::rtl {

class MemCtlRtl final : public mem::MemCtlModel {
 public:
  // The configuration the RTL was verilated with (rg1_memctl_pkg defaults).
  static mem::MemCtlConfig verilated_config();

  // Throws std::invalid_argument if `c` is not verilated_config(): the parameters are compiled in.
  explicit MemCtlRtl(const mem::MemCtlConfig& c = verilated_config());
  ~MemCtlRtl() override;
  MemCtlRtl(const MemCtlRtl&) = delete;
  MemCtlRtl& operator=(const MemCtlRtl&) = delete;

  const mem::MemCtlConfig& config() const override;
  // Throws std::invalid_argument on a request whose burst leaves its row, before the RTL's
  // assertion would stop the process.
  void step(const mem::MemCtlIn& in, mem::MemCtlOut& out) override;
  uint64_t cycles() const override;

  // Writes an FST waveform of every following cycle into `path`, time in this unit's clocks
  // (rtl_model/rtl/fst_wave.h). Throws std::runtime_error naming the path if it cannot be written.
  void trace_to(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rg1::rtl
