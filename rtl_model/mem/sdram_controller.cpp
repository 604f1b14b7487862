#include "rtl_model/mem/sdram_controller.h"

#include <stdexcept>
#include <string>

namespace rg1::mem {

namespace {

bool pow2(uint32_t v) { return v != 0 && (v & (v - 1)) == 0; }
uint32_t log2u(uint32_t v) {
  uint32_t n = 0;
  while ((1u << n) < v) ++n;
  return n;
}
void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("memory controller: ") + what);
}

}  // namespace

void validate(const MemCtlConfig& c) {
  require(c.clients >= 2 && c.clients <= kMaxClients, "clients must be 2..8");
  require(pow2(c.bus_bytes) && c.bus_bytes <= 8, "bus_bytes must be a power of two up to 8");
  require(pow2(c.row_bytes) && c.row_bytes > c.bus_bytes, "row_bytes must be a power of two above bus_bytes");
  require(pow2(c.banks) && c.banks >= 2, "banks must be a power of two >= 2");
  require(c.row_miss_cycles <= 1000, "row_miss_cycles must be at most 1000");
  require(pow2(c.max_burst) && c.max_burst >= 2 && c.max_burst <= c.row_words(),
          "max_burst must be a power of two, 2 .. row_bytes / bus_bytes");
  require(pow2(c.rsp_depth) && c.rsp_depth >= c.max_burst, "rsp_depth must be a power of two >= max_burst");
}

[[noreturn]] void request_crosses_row() { throw std::invalid_argument("memory controller: a burst crosses a row boundary"); }

bool same_outputs(const MemCtlOut& a, const MemCtlOut& b, uint32_t clients, const char** why) {
  const char* w = nullptr;
  for (uint32_t c = 0; c < clients && !w; ++c) {
    const ClientOut &x = a.c[c], &y = b.c[c];
    if (x.req_ready != y.req_ready) w = "req_ready";
    else if (x.wr_beat != y.wr_beat) w = "wr_beat";
    else if (x.wr_done != y.wr_done) w = "wr_done";
    else if (x.rsp_valid != y.rsp_valid) w = "rsp_valid";
    else if (x.rsp_valid && x.rsp_last != y.rsp_last) w = "rsp_last";
    else if (x.rsp_valid && x.rsp_data != y.rsp_data) w = "rsp_data";
  }
  if (!w) {
    if (a.mem_en != b.mem_en) w = "mem_en";
    else if (a.mem_we != b.mem_we) w = "mem_we";
    else if (a.mem_en && a.mem_addr != b.mem_addr) w = "mem_addr";
    else if (a.mem_wdata != b.mem_wdata) w = "mem_wdata";
    else if (a.mem_wstrb != b.mem_wstrb) w = "mem_wstrb";
    else if (a.cnt_busy != b.cnt_busy) w = "cnt_busy";
    else if (a.cnt_row_miss != b.cnt_row_miss) w = "cnt_row_miss";
    else if (a.idle != b.idle) w = "idle";
  }
  if (why) *why = w;
  return w == nullptr;
}

SdramController::SdramController(const MemCtlConfig& c) : cfg_(c) {
  validate(c);
  col_bits_ = log2u(c.row_words());
  bank_bits_ = log2u(c.banks);
  const uint32_t addr_bits = 32 - log2u(c.bus_bytes);
  addr_mask_ = addr_bits >= 32 ? 0xFFFFFFFFu : (1u << addr_bits) - 1;
  len_mask_ = c.max_burst - 1;
  open_valid_.assign(c.banks, 0);
  open_tag_.assign(c.banks, 0);
  rsp_.resize(c.clients);
  for (RspBuffer& r : rsp_) {
    r.data.assign(c.rsp_depth, 0);
    r.last.assign(c.rsp_depth, 0);
  }
}

int SdramController::arbitrate(const MemCtlIn& in) const {
  auto eligible = [&](uint32_t c) {
    const ClientIn& x = in.c[c];
    return x.req_valid && (x.req_write || rsp_[c].reserved + (x.req_len & len_mask_) + 1 <= cfg_.rsp_depth);
  };
  if (eligible(0)) return 0;
  uint32_t cand = rr_;
  for (uint32_t k = 0; k + 1 < cfg_.clients; ++k) {
    if (eligible(cand)) return static_cast<int>(cand);
    cand = cand == cfg_.clients - 1 ? 1 : cand + 1;
  }
  return -1;
}

void SdramController::step(const MemCtlIn& in, MemCtlOut& out) {
  const uint32_t n = cfg_.clients;
  for (uint32_t c = 0; c < n; ++c) check_request(in.c[c], cfg_);
  out = MemCtlOut{};

  // Outputs of this cycle, from the state and the inputs.
  const bool beat = state_ == State::kData;
  const bool last_beat = beat && beats_left_ == 1;
  const bool slot = state_ == State::kIdle || last_beat;
  const int g = slot ? arbitrate(in) : -1;
  const bool accept = g >= 0;

  uint32_t g_addr = 0, g_beats = 0, g_bank = 0, g_tag = 0;
  bool g_hit = false, g_write = false;
  if (accept) {
    const ClientIn& x = in.c[g];
    g_addr = x.req_addr & addr_mask_;
    g_beats = (x.req_len & len_mask_) + 1;
    g_write = x.req_write;
    g_bank = (g_addr >> col_bits_) & (cfg_.banks - 1);
    g_tag = g_addr >> (col_bits_ + bank_bits_);
    g_hit = open_valid_[g_bank] && open_tag_[g_bank] == g_tag;
    out.c[g].req_ready = true;
  }

  out.mem_en = beat;
  out.mem_we = beat && cur_write_;
  out.mem_addr = cur_addr_;
  if (out.mem_we) {
    out.mem_wdata = in.c[cur_client_].wr_data;
    out.mem_wstrb = static_cast<uint8_t>(in.c[cur_client_].wr_strb & ((1u << cfg_.bus_bytes) - 1));
    out.c[cur_client_].wr_beat = true;
    out.c[cur_client_].wr_done = last_beat;
  }
  bool buffers_empty = true;
  for (uint32_t c = 0; c < n; ++c) {
    const RspBuffer& r = rsp_[c];
    out.c[c].rsp_valid = r.count != 0;
    out.c[c].rsp_data = r.data[r.rptr];
    out.c[c].rsp_last = r.last[r.rptr] != 0;
    if (r.count != 0) buffers_empty = false;
  }
  out.cnt_busy = cnt_busy_;
  out.cnt_row_miss = cnt_row_miss_;
  out.idle = state_ == State::kIdle && !rd_valid_ && buffers_empty;

  // The rising edge. Counters first: they look at the state before it changes.
  const bool missed = accept && !(g_hit || cfg_.row_miss_cycles == 0);
  if (in.cnt_clear) {
    cnt_busy_ = 0;
    cnt_row_miss_ = 0;
  } else {
    if (state_ != State::kIdle) ++cnt_busy_;
    if (missed) ++cnt_row_miss_;
  }

  // Response buffers: the previous cycle's read word enters; a handshake leaves.
  for (uint32_t c = 0; c < n; ++c) {
    RspBuffer& r = rsp_[c];
    const bool push = rd_valid_ && rd_client_ == c;
    const bool pop = r.count != 0 && in.c[c].rsp_ready;
    if (push) {
      r.data[r.wptr] = in.mem_rdata;
      r.last[r.wptr] = rd_last_ ? 1 : 0;
      r.wptr = (r.wptr + 1) & (cfg_.rsp_depth - 1);
    }
    if (pop) r.rptr = (r.rptr + 1) & (cfg_.rsp_depth - 1);
    r.count = r.count + (push ? 1 : 0) - (pop ? 1 : 0);
    if (accept && static_cast<uint32_t>(g) == c && !g_write) r.reserved += g_beats;
    if (pop) --r.reserved;
  }
  rd_valid_ = beat && !cur_write_;
  rd_last_ = last_beat;
  rd_client_ = cur_client_;

  if (accept) {
    cur_client_ = static_cast<uint32_t>(g);
    cur_write_ = g_write;
    cur_addr_ = g_addr;
    beats_left_ = g_beats;
    open_valid_[g_bank] = 1;
    open_tag_[g_bank] = g_tag;
    if (g_hit || cfg_.row_miss_cycles == 0) {
      state_ = State::kData;
    } else {
      state_ = State::kOpen;
      miss_left_ = cfg_.row_miss_cycles;
    }
    if (g != 0) rr_ = static_cast<uint32_t>(g) == n - 1 ? 1 : static_cast<uint32_t>(g) + 1;
  } else if (state_ == State::kOpen) {
    if (--miss_left_ == 0) state_ = State::kData;
  } else if (state_ == State::kData) {
    cur_addr_ = (cur_addr_ + 1) & addr_mask_;
    if (--beats_left_ == 0) state_ = State::kIdle;
  }
  ++cycle_;
}

}  // namespace rg1::mem
