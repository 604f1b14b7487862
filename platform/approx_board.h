// The approx chip as a board: a SystemC kernel context of its own, the cycle-approximate chip,
// and a host CPU thread that runs the program over the PCI-like bus. ApproxMmio is that bus
// seen by the driver: accesses report bus errors and dropped bad values, time is the host's
// simulated time, and a wait for the interrupt line sleeps in simulated time (no polling).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "driver/mmio.h"
#include "platform/board.h"
#include "rtl_model/sc/approx_chip.h"
#include "rtl_model/sc/host_cpu.h"

namespace rg1::platform {

class ApproxMmio final : public driver::Mmio {
 public:
  ApproxMmio(sc::HostBus& bus, sc::ApproxChip& chip) : bus_(bus), chip_(chip) {}
  driver::BusResult write(uint32_t addr, uint32_t data) override;
  driver::BusResult read(uint32_t addr, uint32_t& data) override;
  uint64_t now_ps() override { return bus_.now_ps(); }
  bool wait_interrupt(uint64_t timeout_ps) override;

 private:
  sc::HostBus& bus_;
  sc::ApproxChip& chip_;
};

struct ApproxBoardConfig {
  sc::TimingConfig timing;
  chip::ChipConfig chip;
  std::string trace_path;  // a Perfetto / chrome://tracing timeline of the run, when set
  // Another Z unit (the verilated RTL: the rtl fidelity) and its clock count; not owned.
  core::ZUnit* zunit = nullptr;
  std::function<uint64_t()> zunit_clocks;
};

class ApproxBoard final : public Board {
 public:
  explicit ApproxBoard(const ApproxBoardConfig& cfg = {});
  ~ApproxBoard() override;
  // Once per board: SystemC elaborates a context once. Simulated time ends when the program
  // returns (a program that wants the chip's work done calls Device::finish()).
  void run(const Program& program) override;
  uint32_t memory_bytes() const override { return cfg_.chip.memory_bytes; }
  const char* fidelity() const override { return cfg_.zunit ? "rtl" : "approx"; }

  sc::ApproxChip& chip() { return *chip_; }
  // Simulated time when the program returned.
  uint64_t end_ps() const { return end_ps_; }

 private:
  struct Trace;
  ApproxBoardConfig cfg_;
  std::unique_ptr<sc::TimedUnit> zunit_;  // cfg_.zunit and its clocks, as the chip takes units
  std::unique_ptr<sc::ApproxChip> chip_;
  std::unique_ptr<Trace> trace_;
  bool ran_ = false;
  uint64_t end_ps_ = 0;
};

}  // namespace rg1::platform
