#include "rtl_model/rtl/memctl_rtl.h"

#include <stdexcept>

#include "Vrg1_memctl.h"
#include "verilated.h"
#include "rtl_model/rtl/verilated_unit.h"

namespace rg1::rtl {

struct MemCtlRtl::Impl : VerilatedUnit<Vrg1_memctl> {
  Impl()
      : VerilatedUnit<Vrg1_memctl>("memctl", [](auto& t) {
          t.cnt_clear_i = 0;
          for (uint32_t c = 0; c < mem::kPortCount; ++c) {
            t.req_valid_i[c] = 0;
            t.rsp_ready_i[c] = 0;
          }
        }) {
    top->clk_i = 0;  // the first counted clock starts from its low phase
    top->eval();
  }

  void step(const mem::MemCtlIn& in, mem::MemCtlOut& out) {
    const uint32_t n = cfg.clients;
    // The model's ports are references to its arrays; held in locals, the stores below need no
    // reload of `top` and the array addresses after every byte stored (a byte store may alias
    // anything), which was most of this function's time.
    Vrg1_memctl& t = *top;
    auto& req_valid = t.req_valid_i;
    auto& req_write = t.req_write_i;
    auto& req_addr = t.req_addr_i;
    auto& req_len = t.req_len_i;
    auto& wr_data = t.wr_data_i;
    auto& wr_strb = t.wr_strb_i;
    auto& rsp_ready = t.rsp_ready_i;
    // Only the clients the caller may have changed: the others' ports still hold what they were
    // given (a burst's data beats change no input at all).
    for (uint32_t m = in.changed & ((1u << n) - 1); m; m &= m - 1) {
      const uint32_t c = static_cast<uint32_t>(__builtin_ctz(m));
      const mem::ClientIn& x = in.c[c];
      mem::check_request(x, cfg);
      req_valid[c] = x.req_valid;
      req_write[c] = x.req_write;
      req_addr[c] = x.req_addr & 0x1FFFFFFFu;
      req_len[c] = static_cast<uint8_t>(x.req_len & 0xF);
      wr_data[c] = x.wr_data;
      wr_strb[c] = x.wr_strb;
      rsp_ready[c] = x.rsp_ready;
    }
    t.mem_rdata_i = in.mem_rdata;
    t.cnt_clear_i = in.cnt_clear;
    // Low phase: the combinational outputs settle on this cycle's inputs.
    t.clk_i = 0;
    t.eval();
    wave.low(cycle);
    const auto& req_ready = t.req_ready_o;
    const auto& wr_beat = t.wr_beat_o;
    const auto& wr_done = t.wr_done_o;
    const auto& rsp_valid = t.rsp_valid_o;
    const auto& rsp_last = t.rsp_last_o;
    const auto& rsp_data = t.rsp_data_o;
    for (uint32_t c = 0; c < n; ++c) {
      mem::ClientOut& o = out.c[c];
      o.req_ready = req_ready[c];
      o.wr_beat = wr_beat[c];
      o.wr_done = wr_done[c];
      o.rsp_valid = rsp_valid[c];
      o.rsp_last = rsp_last[c];
      o.rsp_data = rsp_data[c];
    }
    out.mem_en = t.mem_en_o;
    out.mem_we = t.mem_we_o;
    out.mem_addr = t.mem_addr_o;
    out.mem_wdata = t.mem_wdata_o;
    out.mem_wstrb = t.mem_wstrb_o;
    out.cnt_busy = t.cnt_busy_o;
    out.cnt_row_miss = t.cnt_row_miss_o;
    out.idle = t.idle_o;
    // Rising edge.
    t.clk_i = 1;
    t.eval();
    wave.high(cycle);
    ++cycle;
  }

  mem::MemCtlConfig cfg = verilated_config();
  uint64_t cycle = 0;
};

mem::MemCtlConfig MemCtlRtl::verilated_config() { return mem::MemCtlConfig{}; }

MemCtlRtl::MemCtlRtl(const mem::MemCtlConfig& c) {
  mem::validate(c);
  if (c != verilated_config())
    throw std::invalid_argument(
        "MemCtlRtl: the RTL is verilated with rg1_memctl_pkg's defaults; other parameters need a "
        "new verilate() target");
  impl_ = std::make_unique<Impl>();
}
MemCtlRtl::~MemCtlRtl() = default;

const mem::MemCtlConfig& MemCtlRtl::config() const { return impl_->cfg; }
void MemCtlRtl::step(const mem::MemCtlIn& in, mem::MemCtlOut& out) {
  impl_->current();
  impl_->step(in, out);
}
uint64_t MemCtlRtl::cycles() const { return impl_->cycle; }

void MemCtlRtl::trace_to(const std::string& path) {
  impl_->current();
  impl_->wave.open(impl_->ctx, *impl_->top, path);
}

}  // namespace rg1::rtl
