// The host CPU: a thread that runs a program (the driver and its client) against the chip over
// a PCI-like bus. Posted writes cost a little bus time and run ahead of the chip within a
// quantum (tlm_quantumkeeper), so the host does not wait() per write; reads wait for the answer.
// This is the bus master only: it knows TLM, not the driver (platform/approx_board.h makes it
// the driver's Mmio).
#pragma once

#include <cstdint>
#include <exception>
#include <functional>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include "rtl_model/sc/timing_config.h"

namespace rg1::sc {

class HostCpu;

// A run of reads in a poll, as the host's quantum keeper sees it: the kernel's time `at`, the
// keeper's local time and its next sync point. Read i happens at at + local (HostTarget waits
// out the annotated delay first), costs `cost`, and the keeper syncs when the read's end reaches
// sync_at, setting the next sync point to the next multiple of the quantum (tlm_quantumkeeper's
// rules with tlm_global_quantum's).
struct PollReads {
  uint64_t at, local, sync_at;
  void step(uint64_t cost, uint64_t quantum);
  // n steps at once: the same state (Timing.PollReadsAdvanceAsTheyStep checks it).
  void advance(uint64_t n, uint64_t cost, uint64_t quantum);
};

// tlm_quantumkeeper, with its next sync point open to HostBus, which accounts for reads the
// kernel did not have to see (HostBus::skip_unchanged_reads) and must leave the keeper as those
// reads would have.
class HostQuantumKeeper : public tlm_utils::tlm_quantumkeeper {
 public:
  uint64_t next_sync_ps() const { return m_next_sync_point.value(); }
  void restore(uint64_t local_ps, uint64_t next_sync_ps) {
    m_local_time = sc_core::sc_time::from_value(local_ps);
    m_next_sync_point = sc_core::sc_time::from_value(next_sync_ps);
  }
  // tlm_quantumkeeper's test, with the kernel's time read inline (asked after every access).
  bool need_sync() const override {
    return sc_core::sc_get_curr_simcontext()->time_stamp() + m_local_time >= m_next_sync_point;
  }
};

// The host's bus port: single 32-bit accesses with their TLM response (TLM_OK_RESPONSE,
// TLM_ADDRESS_ERROR_RESPONSE for a bus error, TLM_GENERIC_ERROR_RESPONSE for a write the
// register dropped as a bad value; see host_target.h).
class HostBus {
 public:
  HostBus(tlm_utils::simple_initiator_socket<HostCpu>& socket, const BusParams& p);

  tlm::tlm_response_status write(uint32_t addr, uint32_t data);
  tlm::tlm_response_status read(uint32_t addr, uint32_t& data);  // data is 0xFFFFFFFF unless OK
  // write(addr + 4 i, data[i]) for i < n, stopping after the first that is not OK: returns the
  // writes that were, and that one's response in `failed` (TLM_OK_RESPONSE when all were). The
  // same transactions, times and keeper as n write() calls, with the payload set up once.
  size_t write_words(uint32_t addr, const uint32_t* data, size_t n, tlm::tlm_response_status& failed);
  // The same, ignoring the response (a read that failed returns 0xFFFFFFFF, a master abort).
  void write32(uint32_t addr, uint32_t data) { write(addr, data); }
  uint32_t read32(uint32_t addr) {
    uint32_t v = 0;
    read(addr, v);
    return v;
  }

  // The host's own time: the kernel's plus how far it has run ahead.
  uint64_t now_ps() const;
  void sync() { qk_.sync(); }
  // Sleeps until `e` fires unless `ready` already holds (an interrupt-driven wait: no polling).
  void wait_until(const sc_core::sc_event& e, const std::function<bool()>& ready);
  // The same with a bound: gives up after `timeout_ps` of simulated time; returns ready().
  bool wait_until(const sc_core::sc_event& e, const std::function<bool()>& ready, uint64_t timeout_ps);

  // Accounts for the reads this host would issue next, one after another, that cannot see a
  // change: while the read after each still starts before the kernel's next pending activity
  // and before `deadline_ps`, no process of the chip can run in between, so the register reads
  // as it did. Each such read costs its bus time and moves the host's clock and quantum keeper
  // exactly as a simulated one would; none enters the kernel. The read just before the next
  // activity stays a real one, so the next access meets the kernel as it did without the skip.
  // For a poll: call it after each read of one register whose read is a function of the chip's
  // state and changes nothing (ApproxChip::read_is_state), with no other access in between.
  // `quiet_until_ps` (0 at the poll's start) carries the time of the chip's next activity from
  // call to call, so a sync with nothing on the way does not end the skipping. Returns the reads
  // accounted for.
  uint64_t skip_unchanged_reads(uint64_t deadline_ps, uint64_t& quiet_until_ps);
  // For a poll whose answer can change only at an event the chip announces (STATUS.FIFO_FREE,
  // which rises only when the command FIFO gives up an entry): after a read that did not end the
  // poll, `sleep(timeout)` sleeps the host until that event or until `timeout` fires, which this
  // notifies for the poll's last read (the first to end at or past `deadline_ps`). The reads that
  // would have come before the wake are accounted for as skip_unchanged_reads does; the next
  // read, the first at or after the wake, is left to the caller, with the keeper as those reads
  // would have left it. A read sees every change the chip makes at its instant
  // (HostTarget::b_transport), so one at the event's own time reads the new value. Returns the
  // reads accounted for.
  uint64_t sleep_through_reads(uint64_t deadline_ps, const std::function<void(const sc_core::sc_event&)>& sleep);

  uint64_t writes() const { return writes_; }
  uint64_t reads() const { return reads_; }  // including those skip_unchanged_reads accounted for
  uint64_t skipped_reads() const { return skipped_reads_; }
  uint64_t bus_ps() const { return bus_ps_; }

 private:
  tlm::tlm_response_status access(tlm::tlm_command cmd, uint32_t addr, uint32_t& data);
  // The keeper as it stands, as a run of reads starts from it.
  PollReads poll_reads() const;
  void account_skipped(uint64_t n);

  tlm_utils::simple_initiator_socket<HostCpu>& socket_;
  HostQuantumKeeper qk_;
  tlm::tlm_generic_payload trans_;
  sc_core::sc_time write_cost_, read_cost_;
  uint64_t quantum_ps_;
  uint64_t read_at_ps_ = UINT64_MAX;  // the kernel's time when the last read was answered
  // sleep_through_reads()'s timeout: one event, so a sleep the FIFO ends leaves nothing in the
  // kernel's queue of timed events (a wait with a timeout would leave its timeout there until it
  // came due, and a long poll-bound run kept about a thousand of them, which made every other
  // timed wait slower). A notification pending for an earlier time stands and wakes the host
  // early, which only costs one read and another sleep.
  sc_core::sc_event poll_timeout_;
  uint64_t writes_ = 0, reads_ = 0, skipped_reads_ = 0, bus_ps_ = 0;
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
