// The chip's end of the host bus: a TLM-2.0 target that decodes each access with the register
// table. FIFO writes enter the command FIFO (a full FIFO stalls the bus, counted); reads answer
// with the chip's state at the host's own time, so they synchronise first. The response says
// how the access ended: OK, ADDRESS_ERROR (a bus error) or GENERIC_ERROR (a bad value, dropped).
#pragma once

#include <functional>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "rtl_model/sc/chip_state.h"

namespace rg1::sc {

class HostTarget : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<HostTarget> socket;

  HostTarget(sc_core::sc_module_name name, ChipState& st);

 private:
  void b_transport(tlm::tlm_generic_payload& t, sc_core::sc_time& delay);
  void push(const chip::Command& c, sc_core::sc_time& delay);
  void wait_quiet();

  ChipState& st_;
  // HostInterface::write's sink, made once: a std::function built per write cost more than the
  // push. It reaches the delay of the write under way through delay_.
  sc_core::sc_time* delay_ = nullptr;
  std::function<void(const chip::Command&)> push_;
};

}  // namespace rg1::sc
