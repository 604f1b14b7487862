#include "rtl_model/rtl/zunit_rtl.h"

#include <stdexcept>
#include <vector>

#include "rtl_model/rtl/sim_env.h"

#include "Vrg1_zunit.h"
#include "verilated.h"
#include "rtl_model/rtl/verilated_unit.h"

namespace rg1::rtl {

namespace {

constexpr uint32_t kTagMask = 0xFFFF;  // the RTL's TagW = 16

}  // namespace

struct ZUnitRtl::Impl : VerilatedUnit<Vrg1_zunit> {
  explicit Impl(const ZRtlEnv& e)
      : VerilatedUnit<Vrg1_zunit>("zunit", [](auto& t) {
          t.in_valid_i = 0;
          t.mem_rd_rsp_valid_i = 0;
          t.cnt_clear_i = 0;
        }), env(e), rng(e.seed) {}

  ZRtlStats run(const ZSample* s, size_t n, core::VideoMemory& mem, uint8_t* pass) {
    current();
    ZRtlStats st;
    const uint64_t start = cycle;
    const uint32_t failed0 = top->cnt_z_failed_o, writes0 = top->cnt_z_writes_o;
    size_t next_in = 0, next_out = 0;
    bool in_offered = false;
    HandshakeWatchdog watchdog(cycle);
    reads.start(env.read_latency);

    while (next_out < n || !top->idle_o) {
      // Drive this cycle's inputs. A valid, once raised, stays up until its handshake.
      if (!in_offered && next_in < n && !rng.chance(env.in_stall)) in_offered = true;
      top->in_valid_i = in_offered;
      if (in_offered) {
        const ZSample& x = s[next_in];
        top->in_addr_i = x.addr;
        top->in_plane_i = static_cast<uint64_t>(x.plane);
        top->in_func_i = static_cast<uint8_t>(x.func);
        top->in_test_i = x.test;
        top->in_write_i = x.write;
        top->in_z24_i = x.z24;
        top->in_tag_i = static_cast<uint16_t>(next_in & kTagMask);
      }
      reads.drive(*top, cycle, rng, env.rd_rsp_stall, env.rd_req_stall);
      writes.drive(*top, rng, env.wr_stall);
      const bool out_ready = !rng.chance(env.out_stall);
      top->out_ready_i = out_ready;

      top->clk_i = 0;
      top->eval();
      wave.low(cycle);

      // Handshakes of this cycle, seen before the edge.
      bool progress = false;
      if (in_offered && top->in_ready_o) {
        ++next_in;
        in_offered = false;
        progress = true;
      }
      if (top->out_valid_o && out_ready) {
        if (next_out >= n || top->out_tag_o != (next_out & kTagMask))
          throw std::runtime_error("ZUnitRtl: result out of order or unrequested");
        pass[next_out++] = top->out_pass_o ? 1 : 0;
        progress = true;
      }
      // Reads see memory before this cycle's write, so the RTL's forwarding keeps results right.
      progress |= reads.handshake(*top, mem, cycle, st.mem_reads);
      progress |= writes.handshake(*top, mem, st.mem_writes);

      top->clk_i = 1;
      top->eval();
      wave.high(cycle);
      ++cycle;
      watchdog.cycle_done(progress, cycle, "ZUnitRtl", "environment never ready?");
    }
    st.cycles = cycle - start;
    st.z_failed = top->cnt_z_failed_o - failed0;
    st.z_writes = top->cnt_z_writes_o - writes0;
    return st;
  }

  ZRtlEnv env;
  StallRng rng;
  ReadPort reads;
  WritePort writes;
  std::vector<ZSample> scratch;  // process_span's samples, kept to avoid an allocation per span
  uint64_t cycle = 0;
};

ZUnitRtl::ZUnitRtl(const ZRtlEnv& env) : impl_(std::make_unique<Impl>(env)) {}
ZUnitRtl::~ZUnitRtl() = default;

void ZUnitRtl::set_env(const ZRtlEnv& env) {
  impl_->env = env;
  impl_->rng = StallRng(env.seed);
}
const ZRtlEnv& ZUnitRtl::env() const { return impl_->env; }
uint64_t ZUnitRtl::cycles() const { return impl_->cycle; }

ZRtlStats ZUnitRtl::run(const ZSample* s, size_t n, core::VideoMemory& mem, uint8_t* pass) {
  return impl_->run(s, n, mem, pass);
}

bool ZUnitRtl::process_span(const core::ZSpan& s, core::VideoMemory& mem, uint8_t* pass,
                            core::ZSpanResult& r) {
  const uint32_t zb = s.z24 ? 4u : 2u;
  r = core::ZSpanResult{};
  if (s.addr % zb != 0 || !mem.contains(s.addr, s.count * zb)) return false;
  std::vector<ZSample>& v = impl_->scratch;
  v.resize(s.count);
  int64_t z = s.z;
  for (uint32_t i = 0; i < s.count; ++i, z += s.dz)
    v[i] = ZSample{s.addr + i * zb, z, s.func, s.test, s.write, s.z24};
  const ZRtlStats st = impl_->run(v.data(), v.size(), mem, pass);
  r.z_failed = st.z_failed;
  r.z_writes = st.z_writes;
  r.cycles = st.cycles;
  r.mem_reads = st.mem_reads;
  r.mem_writes = st.mem_writes;
  return true;
}

void ZUnitRtl::trace_to(const std::string& path) {
  impl_->current();
  impl_->wave.open(impl_->ctx, *impl_->top, path);
}

}  // namespace rg1::rtl
