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
  misses_ = model_misses_ = estimate_ps_ = 0;
  for (uint64_t& b : bytes_) b = 0;
}

uint64_t MemoryController::request_range(Client c, const MemTraffic& t, uint32_t addr, bool write, bool first) {
  if (!model_) return first ? request_first(c, t) : request(c, t);
  estimate(c, t);
  scratch_.clear();
  mem::split_bursts(port_of(c), write, addr, static_cast<uint32_t>(t.bytes), model_->config(), scratch_);
  return play(scratch_);
}

uint64_t MemoryController::request_batch(const std::vector<Client>& clients, const WorkBatch& b) {
  uint64_t end = now_ps();
  if (!model_) {
    for (Client c : clients) {
      const uint64_t done = request(c, b.mem[c]);
      if (done > end) end = done;
    }
    return end;
  }
  uint32_t ports = 0;  // bit p: port p belongs to this unit
  for (Client c : clients) {
    estimate(c, b.mem[c]);
    ports |= 1u << port_of(c);
  }
  scratch_.clear();
  for (const mem::Burst& x : b.bursts)
    if (ports >> x.port & 1u) scratch_.push_back(x);
  return play(scratch_);
}

uint64_t MemoryController::play(std::vector<mem::Burst>& bursts) {
  const uint64_t now = now_ps();
  if (bursts.empty()) return now;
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
  for (size_t i = 1; i < bursts.size(); ++i) bursts[i].after = static_cast<int64_t>(i - 1);
  const mem::DriveStats st = mem::drive(*model_, bursts, cells_, {}, &results_);
  busy_ps_ += st.busy * cycle_ps_;
  model_misses_ += st.row_misses;
  uint64_t done = 0;  // the cycle after the last burst's last beat or response
  for (const mem::BurstResult& r : results_)
    if (r.done + 1 > done) done = r.done + 1;
  free_at_ = (model_->cycles() + offset_) * cycle_ps_;
  return (at + done) * cycle_ps_;
}

}  // namespace rg1::sc
