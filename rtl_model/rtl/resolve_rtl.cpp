#include "rtl_model/rtl/resolve_rtl.h"

#include <stdexcept>

#include "rtl_model/rtl/sim_env.h"

#include "Vrg1_resolve.h"
#include "verilated.h"
#include "rtl_model/rtl/verilated_unit.h"

namespace rg1::rtl {

struct ResolveUnitRtl::Impl : VerilatedUnit<Vrg1_resolve> {
  explicit Impl(const ResolveRtlEnv& e)
      : VerilatedUnit<Vrg1_resolve>("resolve", [](auto& t) {
          t.job_valid_i = 0;
          t.mem_rd_rsp_valid_i = 0;
          t.mem_rd_req_ready_i = 0;
          t.mem_wr_ready_i = 0;
          t.cnt_clear_i = 0;
        }), env(e), rng(e.seed) {}

  ResolveRtlStats run(const core::ResolveJob& j, core::VideoMemory& mem) {
    current();
    ResolveRtlStats st;
    const uint64_t start = cycle;
    const uint32_t pixels0 = top->cnt_pixels_o;
    top->job_src_i = j.sample_base;
    top->job_plane_i = j.plane_bytes;
    top->job_src_pitch_i = j.sample_pitch;
    top->job_dst_i = j.out_base;
    top->job_dst_pitch_i = j.out_pitch;
    top->job_width_i = static_cast<uint16_t>(j.width & 0xFFFu);
    top->job_height_i = static_cast<uint16_t>(j.height & 0xFFFu);
    top->job_aa_i = static_cast<uint8_t>(j.mode);
    top->job_count_i = static_cast<uint8_t>(j.count & 31u);
    top->job_format_i = j.rgb565 ? 1 : 0;
    top->job_dither_i = j.dither;
    bool job_offered = true;
    HandshakeWatchdog watchdog(cycle);
    reads.start(env.read_latency);

    while (job_offered || !top->idle_o) {
      top->job_valid_i = job_offered;
      reads.drive(*top, cycle, rng, env.rd_rsp_stall, env.rd_req_stall);
      writes.drive(*top, rng, env.wr_stall);

      top->clk_i = 0;
      top->eval();
      wave.low(cycle);

      // Handshakes of this cycle, seen before the edge.
      bool progress = false;
      if (job_offered && top->job_ready_o) {
        job_offered = false;
        progress = true;
      }
      // (The output never overlaps the sample planes, so a read's order against this cycle's
      // write cannot matter.)
      progress |= reads.handshake(*top, mem, cycle, st.mem_reads);
      progress |= writes.handshake(*top, mem, st.mem_writes);

      top->clk_i = 1;
      top->eval();
      wave.high(cycle);
      ++cycle;
      watchdog.cycle_done(progress, cycle, "ResolveUnitRtl", "memory never ready?");
    }
    top->job_valid_i = 0;
    if (!reads.idle()) throw std::runtime_error("ResolveUnitRtl: idle with reads unanswered");
    st.cycles = cycle - start;
    st.pixels = top->cnt_pixels_o - pixels0;
    return st;
  }

  ResolveRtlEnv env;
  StallRng rng;
  ReadPort reads;
  WritePort writes;
  uint64_t cycle = 0;
};

ResolveUnitRtl::ResolveUnitRtl(const ResolveRtlEnv& env) : impl_(std::make_unique<Impl>(env)) {}
ResolveUnitRtl::~ResolveUnitRtl() = default;

void ResolveUnitRtl::set_env(const ResolveRtlEnv& env) {
  impl_->env = env;
  impl_->rng = StallRng(env.seed);
}
const ResolveRtlEnv& ResolveUnitRtl::env() const { return impl_->env; }
uint64_t ResolveUnitRtl::cycles() const { return impl_->cycle; }

ResolveRtlStats ResolveUnitRtl::run(const core::ResolveJob& j, core::VideoMemory& mem) { return impl_->run(j, mem); }

bool ResolveUnitRtl::resolve(const core::ResolveJob& j, core::VideoMemory& mem, core::ResolveResult& r) {
  r = core::ResolveResult{};
  if (core::resolve_job_error(j, mem)) return false;
  const ResolveRtlStats st = impl_->run(j, mem);
  r.pixels = st.pixels;
  r.cycles = st.cycles;
  r.mem_reads = st.mem_reads;
  r.mem_writes = st.mem_writes;
  return true;
}

void ResolveUnitRtl::trace_to(const std::string& path) {
  impl_->current();
  impl_->wave.open(impl_->ctx, *impl_->top, path);
}

}  // namespace rg1::rtl
