#include "rtl_model/sc/memory_controller.h"

#include <stdexcept>

namespace rg1::sc {

mem::MemCtlConfig MemoryController::controller_config(const MemoryParams& m) {
  mem::MemCtlConfig c;
  c.bus_bytes = m.bus_bytes;
  c.row_bytes = m.row_bytes;
  c.banks = m.banks;
  c.row_miss_cycles = m.row_miss_cycles;
  return c;
}

void MemoryController::use_model(mem::MemCtlModel* model) {
  if (model) {
    const mem::MemCtlConfig want = controller_config(m_), &have = model->config();
    if (have.bus_bytes != want.bus_bytes || have.row_bytes != want.row_bytes || have.banks != want.banks ||
        have.row_miss_cycles != want.row_miss_cycles || have.clients < mem::kPortCount)
      throw std::invalid_argument(
          "the memory controller model was built for other memory parameters (bus, row, banks, row miss) "
          "than the timing configuration's");
  }
  model_ = model;
}

void MemoryController::reset() {
  const uint64_t now = now_ps();
  busy_ps_ = free_at_ > now ? free_at_ - now : 0;
  for (int c = 0; c < kClientCount; ++c) {
    bytes_at_reset_[c] = moved_now(c, true);
    misses_at_reset_[c] = moved_now(c, false);
  }
  estimate_ps_ = estimate_misses_ = 0;
  busy_at_reset_ = model_ ? model_busy_now() : 0;
}

uint64_t MemoryController::request_range(Client c, const MemTraffic& t, uint32_t addr, bool write, bool first) {
  MemTraffic u = t;
  if (m_.request_order) u.row_misses = pages_.touch(addr, static_cast<uint32_t>(t.bytes));
  if (!model_) return first ? request_first(c, u) : request(c, u);
  scratch_.clear();
  mem::split_bursts(port_of(c), write, addr, static_cast<uint32_t>(t.bytes), model_->config(), scratch_);
  shares_.assign(1, {c, u});
  return play(scratch_, shares_);
}

void MemoryController::batch_shares(const std::vector<Client>& clients, const WorkBatch& b) {
  shares_.clear();
  uint32_t mine = 0;  // bit c: client c belongs to this unit
  for (Client c : clients) {
    shares_.push_back({c, b.mem[c]});
    if (m_.request_order) shares_.back().t.row_misses = 0;
    mine |= 1u << c;
  }
  // A unit without memory traffic (setup, the interpolator) has nothing to replay.
  if (!m_.request_order || mine == 0) return;
  // Summed per client over the replay and handed to the shares once.
  uint64_t misses[kClientCount] = {};
  if (m_.banks <= RowTracer::kBanks) {
    // The recorder followed the batch's accesses per unit (RowTracer): the clients asked for must
    // be exactly one unit's, all of whose accesses are replayed together.
    const int t = row_trace_of(clients.front());
    uint32_t unit = 0;
    for (int c = 0; c < kClientCount; ++c)
      if (row_trace_of(static_cast<Client>(c)) == t) unit |= 1u << c;
    if (t < 0 || mine != unit)
      throw std::invalid_argument("a batch's memory share is replayed for one pipeline unit's clients at a time");
    pages_.replay(b, t, misses);
  } else {
    for (const MemRange& r : b.ranges)
      if (mine >> r.client & 1u) misses[r.client] += pages_.touch(r.addr, r.bytes);
  }
  for (Share& s : shares_) s.t.row_misses += misses[s.client];
}

uint64_t MemoryController::request_batch(const std::vector<Client>& clients, const WorkBatch& b) {
  uint64_t end = now_ps();
  batch_shares(clients, b);
  if (!model_) {
    for (const Share& s : shares_) {
      const uint64_t done = request(s.client, s.t);
      if (done > end) end = done;
    }
    return end;
  }
  uint32_t ports = 0;  // bit p: port p belongs to this unit
  for (Client c : clients) ports |= 1u << port_of(c);
  scratch_.clear();
  for (const mem::Burst& x : b.bursts)
    if (ports >> x.port & 1u) scratch_.push_back(x);
  return play(scratch_, shares_);
}

uint64_t MemoryController::play(const std::vector<mem::Burst>& bursts, const std::vector<Share>& traffic) {
  const uint64_t now = now_ps();
  retire(now);
  uint64_t bytes = 0, est_misses = 0;
  for (const Share& s : traffic) {
    estimate_ps_ += memory_cycles(m_, s.t) * cycle_ps_;
    estimate_misses_ += s.t.row_misses;
    bytes += s.t.bytes;
    est_misses += s.t.row_misses;
  }
  if (bursts.empty() || traffic.empty()) return now;
  // The model has no refresh and no state that idle cycles change, so instead of stepping
  // through the time it stood idle, its cycle 0 moves: it resumes at the first whole cycle not
  // before now, or where its last request ended if that is later (traffic queues as in the
  // arithmetic's reservations).
  const uint64_t now_cycle = (now + cycle_ps_ - 1) / cycle_ps_;
  uint64_t at = model_->cycles() + offset_;
  if (now_cycle > at) {
    offset_ += now_cycle - at;
    at = now_cycle;
  }
  // A unit issues its bursts one after another, each once the one before was granted (the
  // order the recorder's page model sees; window 1 of the calibration, tests/rtl).
  const mem::DriveStats st = player_.play(*model_, bursts, results_);
  uint64_t done = 0;  // the cycle after the last burst's last beat or response
  for (const mem::BurstResult& r : results_)
    if (r.done + 1 > done) done = r.done + 1;

  // The controller's stretch [start, start + done) becomes one segment per client, contiguous
  // with what is queued (a gap before start means the queue has retired), so the counters move
  // as the bytes do; an empty segment covers the cycles the controller takes to fall idle after.
  // Durations and busy time go by bytes, the controller's row misses by the cost model's.
  const uint64_t start = at * cycle_ps_, end = (at + done) * cycle_ps_;
  free_at_ = (model_->cycles() + offset_) * cycle_ps_;
  if (queue_.empty()) head_start_ = start;
  const uint64_t span = end - start, busy = st.busy * cycle_ps_;
  uint64_t dur_left = span, miss_left = st.row_misses, busy_left = busy;
  // Share i of `whole` by weight w of total (the first takes all when the total is 0).
  auto share = [](uint64_t whole, uint64_t w, uint64_t total, size_t i) -> uint64_t {
    if (total == 0) return i == 0 ? whole : 0;
    return static_cast<uint64_t>(static_cast<Wide>(whole) * w / total);
  };
  for (size_t i = 0; i < traffic.size(); ++i) {
    const Share& s = traffic[i];
    const bool last = i + 1 == traffic.size();
    const uint64_t d = last ? dur_left : share(span, s.t.bytes, bytes, i);
    const uint64_t b = last ? busy_left : share(busy, s.t.bytes, bytes, i);
    const uint64_t m = last ? miss_left : share(st.row_misses, s.t.row_misses, est_misses, i);
    dur_left -= d;
    busy_left -= b;
    miss_left -= m;
    queue_.push_back({s.client, s.t.bytes, m, d, b});
  }
  if (free_at_ > end) queue_.push_back({traffic.front().client, 0, 0, free_at_ - end, 0});
  return (at + done) * cycle_ps_;
}

}  // namespace rg1::sc
