// The chip's end of the host bus: a TLM-2.0 target that decodes each access with the register
// table. FIFO writes enter the command FIFO (a full FIFO stalls the bus, counted); reads answer
// with the chip's state at the host's own time, so they synchronise first. The response says
// how the access ended: OK, ADDRESS_ERROR (a bus error) or GENERIC_ERROR (a bad value, dropped).
#pragma once

#include <functional>

#include <systemc>
#include <tlm>

#include "rtl_model/sc/chip_state.h"

namespace rg1::sc {

// The socket's forward interface is the target's own: a host access reaches b_transport through
// one virtual call, not through simple_target_socket's forwarding process and member pointer
// (a mesh upload is tens of thousands of single writes). The host is a loosely timed initiator:
// the target is blocking only, with no DMI (every access has side effects or must be counted)
// and no debug transport.
class HostTarget : public sc_core::sc_module, public tlm::tlm_fw_transport_if<> {
 public:
  tlm::tlm_target_socket<> socket;

  HostTarget(sc_core::sc_module_name name, ChipState& st);

  void b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay) override;
  // An approximately timed access is refused as a command error (TLM_COMPLETED), not converted.
  tlm::tlm_sync_enum nb_transport_fw(tlm::tlm_generic_payload& t, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay) override;
  bool get_direct_mem_ptr(tlm::tlm_generic_payload& t, tlm::tlm_dmi& dmi) override;
  unsigned int transport_dbg(tlm::tlm_generic_payload& t) override;

 private:
  void push(const chip::Command& c, sc_core::sc_time& delay);
  void wait_quiet();

  ChipState& st_;
  // HostInterface::write's sink, made once: a std::function built per write cost more than the
  // push. It reaches the delay of the write under way through delay_.
  sc_core::sc_time* delay_ = nullptr;
  std::function<void(const chip::Command&)> push_;
};

}  // namespace rg1::sc
