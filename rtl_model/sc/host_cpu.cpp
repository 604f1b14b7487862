#include "rtl_model/sc/host_cpu.h"

#include "rtl_model/sc/unit_stats.h"

#include <algorithm>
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
  quantum_ps_ = tlm_utils::tlm_quantumkeeper::get_global_quantum().value();
  qk_.reset();
  trans_.set_data_length(4);
  trans_.set_streaming_width(4);
  trans_.set_byte_enable_ptr(nullptr);
  trans_.set_dmi_allowed(false);
}

uint64_t HostBus::now_ps() const { return sc::now_ps() + qk_.get_local_time().value(); }

tlm::tlm_response_status HostBus::access(tlm::tlm_command cmd, uint32_t addr, uint32_t& data) {
  trans_.set_command(cmd);
  trans_.set_address(addr);
  trans_.set_data_ptr(reinterpret_cast<unsigned char*>(&data));
  trans_.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_time delay = qk_.get_local_time();
  socket_->b_transport(trans_, delay);
  if (cmd == tlm::TLM_READ_COMMAND) read_at_ps_ = sc::now_ps();
  const sc_time cost = cmd == tlm::TLM_WRITE_COMMAND ? write_cost_ : read_cost_;
  delay += cost;
  bus_ps_ += cost.value();
  qk_.set(delay);
  if (qk_.need_sync()) qk_.sync();
  return trans_.get_response_status();
}

tlm::tlm_response_status HostBus::write(uint32_t addr, uint32_t data) {
  ++writes_;
  return access(tlm::TLM_WRITE_COMMAND, addr, data);
}

size_t HostBus::write_words(uint32_t addr, const uint32_t* data, size_t n, tlm::tlm_response_status& failed) {
  // access() of a write, n times. The target reads the word and leaves the buffer alone, so
  // the payload points into the caller's array.
  trans_.set_command(tlm::TLM_WRITE_COMMAND);
  const sc_time cost = write_cost_;
  for (size_t i = 0; i < n; ++i) {
    ++writes_;
    trans_.set_address(addr + 4 * static_cast<uint32_t>(i));
    trans_.set_data_ptr(reinterpret_cast<unsigned char*>(const_cast<uint32_t*>(data + i)));
    trans_.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_time delay = qk_.get_local_time();
    socket_->b_transport(trans_, delay);
    delay += cost;
    bus_ps_ += cost.value();
    qk_.set(delay);
    if (qk_.need_sync()) qk_.sync();
    const tlm::tlm_response_status s = trans_.get_response_status();
    if (s != tlm::TLM_OK_RESPONSE) {
      failed = s;
      return i;
    }
  }
  failed = tlm::TLM_OK_RESPONSE;
  return n;
}

tlm::tlm_response_status HostBus::read(uint32_t addr, uint32_t& data) {
  ++reads_;
  data = 0;
  const tlm::tlm_response_status s = access(tlm::TLM_READ_COMMAND, addr, data);
  if (s != tlm::TLM_OK_RESPONSE) data = 0xFFFFFFFFu;  // a master abort reads as all ones on PCI
  return s;
}

uint64_t HostBus::skip_unchanged_reads(uint64_t deadline_ps, uint64_t& quiet_until_ps) {
  const uint64_t kernel = sc::now_ps();
  if (kernel == read_at_ps_) {
    const uint64_t gap = sc_core::sc_time_to_pending_activity(sc_core::sc_get_curr_simcontext()).value();
    quiet_until_ps = gap > UINT64_MAX - kernel ? UINT64_MAX : kernel + gap;
  } else if (kernel >= quiet_until_ps) {
    return 0;  // the kernel has synced through the chip's next activity since the last read
  }
  const uint64_t limit = std::min(quiet_until_ps, deadline_ps);
  const uint64_t cost = read_cost_.value();
  // The state access() and the target's wait would leave: the kernel's time as the reads would
  // have moved it, the keeper's local time and its next sync point. Read i is at first + i cost;
  // those that end before the limit (first + (i + 1) cost < limit) are skipped.
  PollReads g = poll_reads();
  const uint64_t first = g.at + g.local;
  const uint64_t n = limit > first + cost ? (limit - first - 1) / cost : 0;
  if (n == 0) return 0;
  g.advance(n, cost, quantum_ps_);
  account_skipped(n);
  qk_.restore(g.local, g.sync_at);
  // Nothing is pending before `at`, so the kernel gets there with nothing to do on the way.
  if (g.at > kernel) sc_core::wait(sc_time::from_value(g.at - kernel));
  return n;
}

uint64_t HostBus::sleep_through_reads(uint64_t deadline_ps, const std::function<void(const sc_core::sc_event&)>& sleep) {
  const uint64_t kernel = sc::now_ps(), cost = read_cost_.value();
  PollReads g = poll_reads();
  // Read k of those to come is at first + k cost; the poll's last is the first to end at or past
  // the deadline.
  const uint64_t first = g.at + g.local;
  const uint64_t last_k = deadline_ps > first ? (deadline_ps - first + cost - 1) / cost - 1 : 0;
  if (last_k == 0) return 0;
  poll_timeout_.notify(sc_time::from_value(first + last_k * cost - kernel));
  sleep(poll_timeout_);
  const uint64_t woke = sc::now_ps();
  const uint64_t n = woke > first ? (woke - first + cost - 1) / cost : 0;  // the reads before the wake
  g.advance(n, cost, quantum_ps_);
  account_skipped(n);
  // The kernel is at the wake, which may be past where the reads' syncs had taken it: the next
  // read starts where they would have started it.
  qk_.restore(g.at + g.local - woke, g.sync_at);
  return n;
}

PollReads HostBus::poll_reads() const {
  return {sc::now_ps(), qk_.get_local_time().value(), qk_.next_sync_ps()};
}

void PollReads::step(uint64_t cost, uint64_t quantum) {
  at += local;  // HostTarget::b_transport waits out the annotated delay before it reads
  local = cost;
  if (at + local >= sync_at) {  // need_sync(), then sync()
    at += local;
    local = 0;
    sync_at = at + (quantum ? quantum - at % quantum : 0);
  }
}

void PollReads::advance(uint64_t n, uint64_t cost, uint64_t quantum) {
  if (n == 0) return;
  // Read i ends at e(i) = first + (i + 1) cost. Once a read's end reaches the sync point, the
  // next one is the multiple of the quantum above that end, so after the reads the sync point
  // is the multiple above the last end if any read reached the first one, and the last read
  // synced if its end reached the sync point the reads before it left.
  const uint64_t first = at + local;
  auto sync_after = [&](uint64_t reads) {  // the sync point after `reads` reads
    if (reads == 0) return sync_at;
    const uint64_t e = first + reads * cost;
    if (e < sync_at) return sync_at;
    return quantum ? e - e % quantum + quantum : e;
  };
  const uint64_t before_last = sync_after(n - 1), end = first + n * cost;
  if (end >= before_last) {
    at = end;
    local = 0;
    sync_at = quantum ? end - end % quantum + quantum : end;
  } else {
    at = end - cost;
    local = cost;
    sync_at = before_last;
  }
}

void HostBus::account_skipped(uint64_t n) {
  reads_ += n;
  skipped_reads_ += n;
  bus_ps_ += n * read_cost_.value();
}

void HostBus::wait_until(const sc_core::sc_event& e, const std::function<bool()>& ready) {
  qk_.sync();
  while (!ready()) sc_core::wait(e);
}

bool HostBus::wait_until(const sc_core::sc_event& e, const std::function<bool()>& ready, uint64_t timeout_ps) {
  qk_.sync();
  const uint64_t deadline = sc::now_ps() + timeout_ps;
  for (;;) {
    if (ready()) return true;
    const uint64_t now = sc::now_ps();
    if (now >= deadline) return false;
    sc_core::wait(sc_time::from_value(deadline - now), e);
  }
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
