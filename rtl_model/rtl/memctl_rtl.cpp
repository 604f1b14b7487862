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
    for (uint32_t c = 0; c < n; ++c) {
      const mem::ClientIn& x = in.c[c];
      mem::check_request(x, cfg);
      top->req_valid_i[c] = x.req_valid;
      top->req_write_i[c] = x.req_write;
      top->req_addr_i[c] = x.req_addr & 0x1FFFFFFFu;
      top->req_len_i[c] = static_cast<uint8_t>(x.req_len & 0xF);
      top->wr_data_i[c] = x.wr_data;
      top->wr_strb_i[c] = x.wr_strb;
      top->rsp_ready_i[c] = x.rsp_ready;
    }
    top->mem_rdata_i = in.mem_rdata;
    top->cnt_clear_i = in.cnt_clear;
    // Low phase: the combinational outputs settle on this cycle's inputs.
    top->clk_i = 0;
    top->eval();
    wave.low(cycle);
    for (uint32_t c = 0; c < n; ++c) {
      mem::ClientOut& o = out.c[c];
      o.req_ready = top->req_ready_o[c];
      o.wr_beat = top->wr_beat_o[c];
      o.wr_done = top->wr_done_o[c];
      o.rsp_valid = top->rsp_valid_o[c];
      o.rsp_last = top->rsp_last_o[c];
      o.rsp_data = top->rsp_data_o[c];
    }
    out.mem_en = top->mem_en_o;
    out.mem_we = top->mem_we_o;
    out.mem_addr = top->mem_addr_o;
    out.mem_wdata = top->mem_wdata_o;
    out.mem_wstrb = top->mem_wstrb_o;
    out.cnt_busy = top->cnt_busy_o;
    out.cnt_row_miss = top->cnt_row_miss_o;
    out.idle = top->idle_o;
    // Rising edge.
    top->clk_i = 1;
    top->eval();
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
