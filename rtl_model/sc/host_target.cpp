#include "rtl_model/sc/host_target.h"

#include <cstring>

namespace rg1::sc {

using namespace rg1::regs;
using sc_core::sc_time;
using sc_core::wait;

HostTarget::HostTarget(sc_core::sc_module_name name, ChipState& st)
    : sc_core::sc_module(name), socket("socket"), st_(st), push_([this](const chip::Command& c) { push(c, *delay_); }) {
  socket.bind(*this);
}

tlm::tlm_sync_enum HostTarget::nb_transport_fw(tlm::tlm_generic_payload& t, tlm::tlm_phase& phase, sc_time& delay) {
  (void)phase;
  (void)delay;
  t.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
  return tlm::TLM_COMPLETED;
}

bool HostTarget::get_direct_mem_ptr(tlm::tlm_generic_payload& t, tlm::tlm_dmi& dmi) {
  (void)t;
  dmi.allow_none();
  return false;
}

unsigned int HostTarget::transport_dbg(tlm::tlm_generic_payload& t) {
  (void)t;
  return 0;
}

void HostTarget::push(const chip::Command& c, sc_time& delay) {
  if (st_.cmd.full()) {
    // PCI would retry the write until the target takes it: the host is held, and the time it
    // loses starts where its own clock had got to.
    ++st_.host.fifo_stalls;
    wait(delay);
    delay = sc_core::SC_ZERO_TIME;
    const uint64_t t0 = now_ps();
    while (st_.cmd.full()) st_.cmd.wait_read();
    st_.host_stall_ps += now_ps() - t0;
  }
  st_.cmd.push(c);
  if (c.addr == CMD_SWAP) ++st_.swaps_pending;
}

void HostTarget::wait_quiet() {
  while (!st_.quiet()) wait(st_.quieted);
}

void HostTarget::b_transport(tlm::tlm_generic_payload& t, sc_time& delay) {
  if (t.get_data_length() != 4 || t.get_byte_enable_ptr() != nullptr) {
    t.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  const uint32_t addr = static_cast<uint32_t>(t.get_address());
  uint32_t data = 0;
  chip::BusStatus s;
  if (t.is_write()) {
    std::memcpy(&data, t.get_data_ptr(), 4);
    if (addr % 4 == 0 && addr >= MEMORY_BASE && addr - MEMORY_BASE < MEMORY_SIZE) {
      // A word of video memory, the upload's case: HostInterface::write would push it as it
      // is, through the sink.
      push({addr, data}, delay);
      t.set_response_status(tlm::TLM_OK_RESPONSE);
      return;
    }
    delay_ = &delay;
    s = st_.host.write(addr, data, push_);
  } else {
    wait(delay);
    delay = sc_core::SC_ZERO_TIME;
    // A read sees everything the chip does at its instant. Which of the processes due at one
    // time runs first is the kernel's affair (SystemC leaves it open), so the read waits for the
    // others to finish theirs: its value is then a function of the time alone, which is what lets
    // a poll sleep through reads (HostBus::sleep_through_reads) and answer as the reads would.
    while (sc_core::sc_pending_activity_at_current_time()) wait(sc_core::SC_ZERO_TIME);
    if (addr >= MEMORY_BASE && addr - MEMORY_BASE < MEMORY_SIZE) {
      // Reads of video memory see every earlier write drawn, then take their turn at memory.
      wait_quiet();
      const uint64_t done = st_.mem.request_range(kHost, {4, 1}, addr - MEMORY_BASE, false);
      delay += sc_time::from_value(done - now_ps());
    }
    s = st_.host.read(addr, data);
    std::memcpy(t.get_data_ptr(), &data, 4);
  }
  switch (s) {
    case chip::BusStatus::Ok: t.set_response_status(tlm::TLM_OK_RESPONSE); break;
    case chip::BusStatus::Error: t.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE); break;
    // The transfer reached a register that refused the value: the initiator must learn it was
    // dropped, so it is not answered OK.
    case chip::BusStatus::BadValue: t.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE); break;
  }
}

}  // namespace rg1::sc
