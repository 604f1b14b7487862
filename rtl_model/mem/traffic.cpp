#include "rtl_model/mem/traffic.h"

#include <deque>
#include <stdexcept>

namespace rg1::mem {

namespace {

// splitmix64: write data and strobes as a function of (seed, burst, beat), the same on every
// platform, so a failing run replays.
uint64_t mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class Rng {
 public:
  explicit Rng(uint64_t seed) : s_(seed) {}
  bool chance(uint32_t p) { return p != 0 && (mix(s_++) >> 56) < p; }

 private:
  uint64_t s_;
};

struct Beat {
  uint64_t data;
  uint8_t strb;
};

struct Expect {
  uint64_t data;
  size_t burst;
  bool last;
};

uint8_t strb_of(const Burst& b, uint32_t k, uint64_t h, uint32_t bus_bytes) {
  const uint8_t all = static_cast<uint8_t>((1u << bus_bytes) - 1);
  if (b.random_strb) return static_cast<uint8_t>(h >> 56) & all;
  uint8_t s = all;
  if (k == 0) s &= b.first_strb;
  if (k + 1 == b.words) s &= b.last_strb;
  return s;
}

}  // namespace

void WordArray::write(uint32_t a, uint64_t data, uint8_t strb) {
  if (a >= w_.size()) return;
  uint64_t mask = 0;
  for (uint32_t i = 0; i < 8; ++i)
    if (strb >> i & 1u) mask |= uint64_t{0xFF} << (8 * i);
  w_[a] = (w_[a] & ~mask) | (data & mask);
}

void split_bursts(uint8_t port, bool write, uint32_t byte_addr, uint32_t bytes, const MemCtlConfig& c,
                  std::vector<Burst>& out) {
  if (bytes == 0) return;
  const uint32_t bb = c.bus_bytes, rw = c.row_words();
  const uint64_t end = uint64_t{byte_addr} + bytes;  // exclusive
  uint32_t w = byte_addr / bb;
  const uint32_t last_w = static_cast<uint32_t>((end - 1) / bb);
  const uint8_t all = static_cast<uint8_t>((1u << bb) - 1);
  const uint8_t first = static_cast<uint8_t>((all << (byte_addr % bb)) & all);
  const uint32_t tail = static_cast<uint32_t>(end - uint64_t{last_w} * bb);  // bytes used in the last word
  const uint8_t last = static_cast<uint8_t>(all >> (bb - tail));
  while (w <= last_w) {
    const uint32_t to_row = rw - (w & (rw - 1));
    uint32_t n = last_w - w + 1;
    if (n > to_row) n = to_row;
    if (n > c.max_burst) n = c.max_burst;
    Burst b;
    b.port = port;
    b.write = write;
    b.addr = w;
    b.words = n;
    b.first_strb = w == byte_addr / bb ? first : all;
    b.last_strb = w + n - 1 == last_w ? last : all;
    out.push_back(b);
    w += n;
  }
}

DriveStats drive(MemCtlModel& m, const std::vector<Burst>& bursts, WordArray& array,
                 const DriveOptions& opts, std::vector<BurstResult>* results) {
  const MemCtlConfig& cfg = m.config();
  const uint32_t n = cfg.clients;
  std::vector<BurstResult> local;
  std::vector<BurstResult>& res = results ? *results : local;
  res.assign(bursts.size(), BurstResult{});
  std::vector<uint8_t> granted(bursts.size(), 0);

  std::vector<std::deque<size_t>> queue(n);   // bursts not yet granted, per port in order
  std::vector<std::deque<Beat>> beats(n);     // write beats granted, not yet taken
  std::vector<std::deque<size_t>> writes(n);  // write bursts granted, not yet done
  std::vector<std::deque<Expect>> expect(n);  // words granted reads must return
  for (size_t i = 0; i < bursts.size(); ++i) {
    const Burst& b = bursts[i];
    if (b.port >= n || b.words == 0 || b.words > cfg.max_burst)
      throw std::invalid_argument("drive: burst " + std::to_string(i) + " has a bad port or length");
    if (b.after >= static_cast<int64_t>(i))
      throw std::invalid_argument("drive: burst " + std::to_string(i) + " waits for a later burst");
    queue[b.port].push_back(i);
  }

  WordArray shadow = array;  // memory as the grant order says it must be
  Rng rng(opts.seed ^ 0x5DEECE66Dull);
  DriveStats st;
  MemCtlIn in;
  MemCtlOut out;
  uint64_t rdata = 0;
  size_t remaining = bursts.size();
  uint64_t cycle = 0, last_progress = 0;
  uint32_t cnt_busy0 = 0, cnt_miss0 = 0;
  bool first = true;

  for (;;) {
    for (uint32_t c = 0; c < n; ++c) {
      ClientIn& x = in.c[c];
      x = ClientIn{};
      if (!queue[c].empty()) {
        const size_t i = queue[c].front();
        const Burst& b = bursts[i];
        if (b.not_before <= cycle && (b.after < 0 || granted[static_cast<size_t>(b.after)])) {
          x.req_valid = true;
          x.req_write = b.write;
          x.req_addr = b.addr;
          x.req_len = b.words - 1;
        }
      }
      if (!beats[c].empty()) {
        x.wr_data = beats[c].front().data;
        x.wr_strb = beats[c].front().strb;
      }
      x.rsp_ready = !rng.chance(opts.rsp_stall);
    }
    in.mem_rdata = rdata;
    m.step(in, out);
    if (first) {
      // The counters before this call's traffic: the values shown in its first cycle.
      cnt_busy0 = out.cnt_busy;
      cnt_miss0 = out.cnt_row_miss;
      first = false;
    }
    bool progress = false;

    // Grants first: the array sees this cycle's beat of the burst before, never of this grant.
    for (uint32_t c = 0; c < n; ++c) {
      if (!(in.c[c].req_valid && out.c[c].req_ready)) continue;
      const size_t i = queue[c].front();
      queue[c].pop_front();
      const Burst& b = bursts[i];
      granted[i] = 1;
      res[i].grant = cycle;
      --remaining;
      progress = true;
      if (b.write) {
        for (uint32_t k = 0; k < b.words; ++k) {
          const uint64_t h = mix(opts.seed * 0x100000001B3ull + i * 131 + k);
          const Beat bt{mix(h), strb_of(b, k, h, cfg.bus_bytes)};
          beats[c].push_back(bt);
          shadow.write(b.addr + k, bt.data, bt.strb);
        }
        writes[c].push_back(i);
        st.words_written += b.words;
      } else {
        for (uint32_t k = 0; k < b.words; ++k)
          expect[c].push_back({shadow.read(b.addr + k), i, k + 1 == b.words});
        st.words_read += b.words;
      }
    }
    for (uint32_t c = 0; c < n; ++c) {
      const ClientOut& o = out.c[c];
      if (o.wr_beat) {
        if (beats[c].empty()) throw std::runtime_error("drive: write beat taken from a port with none");
        beats[c].pop_front();
        progress = true;
      }
      if (o.wr_done) {
        if (writes[c].empty()) throw std::runtime_error("drive: write done on a port with none");
        res[writes[c].front()].done = cycle;
        writes[c].pop_front();
      }
      if (o.rsp_valid && in.c[c].rsp_ready) {
        if (expect[c].empty()) throw std::runtime_error("drive: response on port " + std::to_string(c) + " unasked");
        const Expect e = expect[c].front();
        expect[c].pop_front();
        if (o.rsp_data != e.data || o.rsp_last != e.last)
          throw std::runtime_error("drive: port " + std::to_string(c) + " burst " + std::to_string(e.burst) +
                                   " read a wrong word at cycle " + std::to_string(cycle));
        if (e.last) res[e.burst].done = cycle;
        progress = true;
      }
    }
    if (out.mem_en) {
      if (out.mem_we) {
        array.write(out.mem_addr, out.mem_wdata, out.mem_wstrb);
      } else {
        rdata = array.read(out.mem_addr);
      }
      progress = true;
    }
    ++cycle;
    if (progress) {
      last_progress = cycle;
    } else if (cycle - last_progress > opts.watchdog) {
      throw std::runtime_error("drive: no progress for " + std::to_string(opts.watchdog) + " cycles");
    }
    if (remaining == 0 && out.idle) {
      bool pending = false;
      for (uint32_t c = 0; c < n; ++c)
        pending = pending || !beats[c].empty() || !writes[c].empty() || !expect[c].empty();
      if (!pending) break;
    }
  }
  st.cycles = cycle;
  st.busy = out.cnt_busy - cnt_busy0;
  st.row_misses = out.cnt_row_miss - cnt_miss0;
  return st;
}

DriveStats BurstPlayer::play(MemCtlModel& m, const std::vector<Burst>& bursts, std::vector<BurstResult>& results,
                             uint64_t watchdog) {
  const MemCtlConfig& cfg = m.config();
  const uint32_t n = cfg.clients;
  for (size_t i = 0; i < bursts.size(); ++i) {
    const Burst& b = bursts[i];
    if (b.port >= n || b.words == 0 || b.words > cfg.max_burst)
      throw std::invalid_argument("burst player: burst " + std::to_string(i) + " has a bad port or length");
  }
  results.assign(bursts.size(), BurstResult{});
  for (uint32_t c = 0; c < n; ++c) {
    in_.c[c] = ClientIn{};
    in_.c[c].rsp_ready = true;  // as drive() without stalls
    writes_[c] = PortQueue{};
    reads_[c] = PortQueue{};
  }
  in_.mem_rdata = 0;
  in_.cnt_clear = false;
  in_.changed = ~0u;  // the model may hold another caller's inputs: all of them go in first
  DriveStats st;
  const uint8_t all = static_cast<uint8_t>((1u << cfg.bus_bytes) - 1);
  size_t next = 0;        // the burst offered (or to offer) now
  size_t open = 0;        // granted, not done
  uint32_t writing = 0;   // bit c: port c has a granted write with beats to come
  uint64_t cycle = 0, last_progress = 0;
  uint32_t cnt_busy0 = 0, cnt_miss0 = 0;
  // The first burst is offered in the first cycle, each later one in the cycle after the grant
  // of the one before, as drive() sees its `after` granted.
  if (!bursts.empty()) {
    const Burst& b = bursts[0];
    ClientIn& x = in_.c[b.port];
    x.req_valid = true;
    x.req_write = b.write;
    x.req_addr = b.addr;
    x.req_len = b.words - 1;
  }
  for (;;) {
    // Write beats: each port with a granted write shows its oldest burst's next strobe.
    for (uint32_t w = writing; w; w &= w - 1) {
      const uint32_t c = static_cast<uint32_t>(__builtin_ctz(w));
      const Open& o = writes_[c].front();
      const Burst& b = bursts[o.burst];
      uint8_t s = all;
      if (o.left == b.words) s &= b.first_strb;
      if (o.left == 1) s &= b.last_strb;
      if (in_.c[c].wr_strb != s) {
        in_.c[c].wr_strb = s;
        in_.changed |= 1u << c;
      }
    }
    m.step(in_, out_);
    in_.changed = 0;
    if (cycle == 0) {
      cnt_busy0 = out_.cnt_busy;
      cnt_miss0 = out_.cnt_row_miss;
    }
    bool progress = false;
    bool granted = false;
    if (next < bursts.size()) {
      const Burst& b = bursts[next];
      if (out_.c[b.port].req_ready) {
        results[next].grant = cycle;
        const Open o{static_cast<uint32_t>(next), b.words};
        if (b.write) {
          writes_[b.port].v.push_back(o);
          writing |= 1u << b.port;
          st.words_written += b.words;
        } else {
          reads_[b.port].v.push_back(o);
          st.words_read += b.words;
        }
        ++open;
        in_.c[b.port].req_valid = false;
        in_.changed |= 1u << b.port;
        ++next;
        granted = progress = true;
      }
    }
    for (uint32_t c = 0; c < n; ++c) {
      const ClientOut& o = out_.c[c];
      if (o.wr_beat) {
        PortQueue& q = writes_[c];
        if (q.empty() || q.front().left == 0) throw std::runtime_error("burst player: write beat taken from a port with none");
        progress = true;
        if (--q.front().left == 0 && !o.wr_done)
          throw std::runtime_error("burst player: a write's last beat without its done");
      }
      if (o.wr_done) {
        PortQueue& q = writes_[c];
        if (q.empty() || q.front().left != 0) throw std::runtime_error("burst player: write done on a port with none");
        results[q.front().burst].done = cycle;
        q.pop();
        --open;
        if (q.empty() || q.front().left == 0) writing &= ~(1u << c);
      }
      if (o.rsp_valid) {  // always taken
        PortQueue& q = reads_[c];
        if (q.empty()) throw std::runtime_error("burst player: response on port " + std::to_string(c) + " unasked");
        const bool last = --q.front().left == 0;
        if (o.rsp_last != last) throw std::runtime_error("burst player: a read's last word out of place");
        if (last) {
          results[q.front().burst].done = cycle;
          q.pop();
          --open;
        }
        progress = true;
      }
    }
    if (out_.mem_en) progress = true;
    // The next burst goes up for the next cycle, once this one's grant is seen.
    if (granted && next < bursts.size()) {
      const Burst& b = bursts[next];
      ClientIn& x = in_.c[b.port];
      x.req_valid = true;
      x.req_write = b.write;
      x.req_addr = b.addr;
      x.req_len = b.words - 1;
      in_.changed |= 1u << b.port;
    }
    ++cycle;
    if (progress) {
      last_progress = cycle;
    } else if (cycle - last_progress > watchdog) {
      throw std::runtime_error("burst player: no progress for " + std::to_string(watchdog) + " cycles");
    }
    if (next == bursts.size() && open == 0 && out_.idle) break;
  }
  st.cycles = cycle;
  st.busy = out_.cnt_busy - cnt_busy0;
  st.row_misses = out_.cnt_row_miss - cnt_miss0;
  return st;
}

Lockstep::Lockstep(MemCtlModel& a, MemCtlModel& b) : a_(a), b_(b) {
  if (a.config() != b.config()) throw std::invalid_argument("lockstep: the two models differ in configuration");
}

void Lockstep::step(const MemCtlIn& in, MemCtlOut& out) {
  MemCtlOut other;
  a_.step(in, out);
  b_.step(in, other);
  const char* why = nullptr;
  if (!same_outputs(out, other, a_.config().clients, &why))
    throw std::runtime_error(std::string("lockstep: ") + why + " differs at cycle " +
                             std::to_string(a_.cycles() - 1));
  ++compared_;
}

}  // namespace rg1::mem
