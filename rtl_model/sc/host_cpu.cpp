#include "rtl_model/sc/host_cpu.h"

#include <cmath>
#include <utility>

namespace rg1::sc {

using sc_core::sc_time;

namespace {
sc_time bus_clocks(const BusParams& p, uint32_t clocks) {
  return sc_time::from_value(static_cast<uint64_t>(std::llround(1e12 * clocks / p.clock_hz)));
}
}  // namespace

HostBus::HostBus(tlm_utils::simple_initiator_socket<HostCpu>& socket, const BusParams& p)
    : socket_(socket), write_cost_(bus_clocks(p, p.write_clocks)), read_cost_(bus_clocks(p, p.read_clocks)) {
  tlm_utils::tlm_quantumkeeper::set_global_quantum(sc_time(p.quantum_ns, sc_core::SC_NS));
  qk_.reset();
  trans_.set_data_length(4);
  trans_.set_streaming_width(4);
  trans_.set_byte_enable_ptr(nullptr);
  trans_.set_dmi_allowed(false);
}

uint64_t HostBus::now_ps() const { return (sc_core::sc_time_stamp() + qk_.get_local_time()).value(); }

void HostBus::access(tlm::tlm_command cmd, uint32_t addr, uint32_t& data) {
  trans_.set_command(cmd);
  trans_.set_address(addr);
  trans_.set_data_ptr(reinterpret_cast<unsigned char*>(&data));
  trans_.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_time delay = qk_.get_local_time();
  socket_->b_transport(trans_, delay);
  const sc_time cost = cmd == tlm::TLM_WRITE_COMMAND ? write_cost_ : read_cost_;
  delay += cost;
  bus_ps_ += cost.value();
  qk_.set(delay);
  if (qk_.need_sync()) qk_.sync();
}

void HostBus::write32(uint32_t addr, uint32_t data) {
  ++writes_;
  access(tlm::TLM_WRITE_COMMAND, addr, data);
}

uint32_t HostBus::read32(uint32_t addr) {
  ++reads_;
  uint32_t data = 0;
  access(tlm::TLM_READ_COMMAND, addr, data);
  // A master abort reads as all ones on PCI.
  return trans_.is_response_ok() ? data : 0xFFFFFFFFu;
}

void HostBus::wait_until(const sc_core::sc_event& e, const std::function<bool()>& ready) {
  qk_.sync();
  while (!ready()) sc_core::wait(e);
}

HostCpu::HostCpu(sc_core::sc_module_name name, const BusParams& p, Program program)
    : sc_core::sc_module(name), socket("socket"), bus_(socket, p), program_(std::move(program)) {
  SC_THREAD(run);
}

void HostCpu::run() {
  try {
    program_(bus_);
    bus_.sync();
  } catch (...) {
    error_ = std::current_exception();
  }
  sc_core::sc_stop();
}

}  // namespace rg1::sc
