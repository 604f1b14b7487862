#include "rtl_model/rtl/resolve_rtl.h"

#include <deque>
#include <stdexcept>

#include "rtl_model/rtl/sim_env.h"

#include "Vrg1_resolve.h"
#include "verilated.h"
#include "rtl_model/rtl/verilated_unit.h"

namespace rg1::rtl {

namespace {

// Cycles without any handshake after which run() gives up: far above any latency the tests
// use; only a hung pipeline (or a memory that never answers) gets there.
constexpr uint64_t kWatchdogCycles = 100000;

struct PendingRead {
  uint32_t data;
  uint64_t ready_at;  // first cycle the response may be presented
};

}  // namespace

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
    const uint32_t latency = env.read_latency ? env.read_latency : 1;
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
    bool job_offered = true, rsp_offered = false;
    uint64_t last_progress = cycle;
    reads.clear();

    while (job_offered || !top->idle_o) {
      top->job_valid_i = job_offered;
      if (!rsp_offered && !reads.empty() && reads.front().ready_at <= cycle && !rng.chance(env.rd_rsp_stall))
        rsp_offered = true;
      top->mem_rd_rsp_valid_i = rsp_offered;
      if (rsp_offered) top->mem_rd_rsp_data_i = reads.front().data;
      const bool rd_req_ready = !rng.chance(env.rd_req_stall);
      const bool wr_ready = !rng.chance(env.wr_stall);
      top->mem_rd_req_ready_i = rd_req_ready;
      top->mem_wr_ready_i = wr_ready;

      top->clk_i = 0;
      top->eval();
      wave.low(cycle);

      // Handshakes of this cycle, seen before the edge.
      bool progress = false;
      if (job_offered && top->job_ready_o) {
        job_offered = false;
        progress = true;
      }
      if (rsp_offered && top->mem_rd_rsp_ready_o) {
        reads.pop_front();
        rsp_offered = false;
        progress = true;
      }
      // The read samples memory before this cycle's write lands (the output never overlaps
      // the sample planes, so the order cannot matter).
      if (top->mem_rd_req_valid_o && rd_req_ready) {
        reads.push_back({read_word(mem, top->mem_rd_req_addr_o), cycle + latency});
        ++st.mem_reads;
        progress = true;
      }
      if (top->mem_wr_valid_o && wr_ready) {
        write_word(mem, top->mem_wr_addr_o, top->mem_wr_data_o, top->mem_wr_strb_o);
        ++st.mem_writes;
        progress = true;
      }

      top->clk_i = 1;
      top->eval();
      wave.high(cycle);
      ++cycle;
      if (progress) {
        last_progress = cycle;
      } else if (cycle - last_progress > kWatchdogCycles) {
        throw std::runtime_error("ResolveUnitRtl: no handshake for too long (memory never ready?)");
      }
    }
    top->job_valid_i = 0;
    if (!reads.empty()) throw std::runtime_error("ResolveUnitRtl: idle with reads unanswered");
    st.cycles = cycle - start;
    st.pixels = top->cnt_pixels_o - pixels0;
    return st;
  }

  ResolveRtlEnv env;
  StallRng rng;
  std::deque<PendingRead> reads;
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
