// The host CPU: a thread that runs a program (the driver and its client) against the chip over
// a PCI-like bus. Posted writes cost a little bus time and run ahead of the chip within a
// quantum (tlm_quantumkeeper), so the host does not wait() per write; reads wait for the answer.
#pragma once

#include <cstdint>
#include <exception>
#include <functional>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include "driver/mmio.h"
#include "rtl_model/sc/timing_config.h"

namespace rg1::sc {

class HostCpu;

// The driver's Mmio backend in the approx fidelity.
class HostBus final : public driver::Mmio {
 public:
  HostBus(tlm_utils::simple_initiator_socket<HostCpu>& socket, const BusParams& p);

  void write32(uint32_t addr, uint32_t data) override;
  uint32_t read32(uint32_t addr) override;

  // The host's own time: the kernel's plus how far it has run ahead.
  uint64_t now_ps() const;
  void sync() { qk_.sync(); }
  // Sleeps until `e` fires unless `ready` already holds (an interrupt-driven wait: no polling).
  void wait_until(const sc_core::sc_event& e, const std::function<bool()>& ready);

  uint64_t writes() const { return writes_; }
  uint64_t reads() const { return reads_; }
  uint64_t bus_ps() const { return bus_ps_; }

 private:
  void access(tlm::tlm_command cmd, uint32_t addr, uint32_t& data);

  tlm_utils::simple_initiator_socket<HostCpu>& socket_;
  tlm_utils::tlm_quantumkeeper qk_;
  tlm::tlm_generic_payload trans_;
  sc_core::sc_time write_cost_, read_cost_;
  uint64_t writes_ = 0, reads_ = 0, bus_ps_ = 0;
};

class HostCpu : public sc_core::sc_module {
 public:
  using Program = std::function<void(HostBus&)>;
  tlm_utils::simple_initiator_socket<HostCpu> socket;

  SC_HAS_PROCESS(HostCpu);
  // Runs `program` once, then stops the simulation.
  HostCpu(sc_core::sc_module_name name, const BusParams& p, Program program);

  HostBus& bus() { return bus_; }
  // What the program threw, for the caller of sc_start to rethrow.
  std::exception_ptr error() const { return error_; }

 private:
  void run();

  HostBus bus_;
  Program program_;
  std::exception_ptr error_;
};

}  // namespace rg1::sc
