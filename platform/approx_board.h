// The approx chip as a board: a SystemC kernel context of its own, the cycle-approximate chip,
// and a host CPU thread that runs the program over the PCI-like bus. ApproxMmio is that bus
// seen by the driver: accesses report bus errors and dropped bad values, time is the host's
// simulated time, and a wait for the interrupt line sleeps in simulated time (no polling).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "driver/mmio.h"
#include "platform/board.h"
#include "rtl_model/sc/approx_chip.h"
#include "rtl_model/sc/host_cpu.h"
#include "rtl_model/sc/timed_unit.h"

namespace rg1::platform {

class ApproxMmio final : public driver::Mmio {
 public:
  ApproxMmio(sc::HostBus& bus, sc::ApproxChip& chip) : bus_(bus), chip_(chip) {}
  driver::BusResult write(uint32_t addr, uint32_t data) override;
  driver::BusResult read(uint32_t addr, uint32_t& data) override;
  size_t write_words(uint32_t addr, const uint32_t* data, size_t n, driver::BusResult& failed) override;
  uint64_t now_ps() override { return bus_.now_ps(); }
  bool wait_interrupt(uint64_t timeout_ps) override;
  // Reads of a register the chip cannot change between its events are simulated only where the
  // chip does something (HostBus::skip_unchanged_reads); a poll of STATUS.FIFO_FREE alone sleeps
  // until the command FIFO gives up an entry (HostBus::sleep_through_reads). Either way the
  // count, the values and the host's time are those of every read made.
  uint32_t poll(uint32_t addr, uint32_t mask, const std::function<bool(uint32_t)>& done, uint64_t deadline_ps,
                uint64_t& reads) override;

 private:
  sc::HostBus& bus_;
  sc::ApproxChip& chip_;
};

struct ApproxBoardConfig {
  sc::TimingConfig timing;
  chip::ChipConfig chip;
  std::string trace_path;  // a Perfetto / chrome://tracing timeline of the run, when set
  // Unit implementations that keep their own time (the verilated RTL: the rtl fidelity), in
  // place of the C++ cores and of their cost models; not owned (sim/render/rtl_units.h builds them).
  std::vector<sc::TimedUnit*> timed_units;
};

class ApproxBoard final : public Board {
 public:
  explicit ApproxBoard(const ApproxBoardConfig& cfg = {});
  ~ApproxBoard() override;
  // Once per board: SystemC elaborates a context once. Simulated time ends when the program
  // returns (a program that wants the chip's work done calls Device::finish()).
  void run(const Program& program) override;
  uint32_t memory_bytes() const override { return cfg_.chip.memory_bytes; }
  const char* fidelity() const override { return cfg_.timed_units.empty() ? "approx" : "rtl"; }

  sc::ApproxChip& chip() { return *chip_; }
  // Simulated time when the program returned.
  uint64_t end_ps() const { return end_ps_; }

 private:
  struct Trace;
  ApproxBoardConfig cfg_;
  std::unique_ptr<sc::ApproxChip> chip_;
  std::unique_ptr<Trace> trace_;
  bool ran_ = false;
  uint64_t end_ps_ = 0;
};

}  // namespace rg1::platform
