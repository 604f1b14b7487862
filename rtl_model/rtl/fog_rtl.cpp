#include "rtl_model/rtl/fog_rtl.h"

#include <stdexcept>
#include <vector>

#include "rtl_model/rtl/sim_env.h"

#include "Vrg1_fog.h"
#include "verilated.h"
#include "rtl_model/rtl/verilated_unit.h"

namespace rg1::rtl {

namespace {

// FOG_CTRL.MODE values (rg1_regs.json) and the unit's decode inputs for each core::FogFunc.
struct PortFunc {
  uint8_t mode;
  bool per_pixel, step;
};
PortFunc port_func(core::FogFunc f) {
  switch (f) {
    case core::FogFunc::Off: return {0, false, false};
    case core::FogFunc::Vertex: return {1, false, false};
    case core::FogFunc::Linear: return {1, true, false};
    case core::FogFunc::Step: return {1, true, true};
    case core::FogFunc::Exp: return {2, true, false};
    case core::FogFunc::Exp2: return {3, true, false};
  }
  return {0, false, false};
}

constexpr uint64_t kSlopeMask = (uint64_t{1} << 37) - 1;  // in_g_i is 37 bits

}  // namespace

struct FogUnitRtl::Impl : VerilatedUnit<Vrg1_fog> {
  explicit Impl(const FogRtlEnv& e)
      : VerilatedUnit<Vrg1_fog>("fog", [](auto& t) {
          t.in_valid_i = 0;
          t.out_ready_i = 0;
        }), env(e), rng(e.seed) {}

  void drive(const FogSample& x) {
    const PortFunc pf = port_func(x.c.func);
    top->in_mode_i = pf.mode;
    top->in_per_pixel_i = pf.per_pixel;
    top->in_step_i = pf.step;
    top->in_v_i = static_cast<uint64_t>(x.v);
    top->in_q_i = static_cast<uint64_t>(x.q);
    top->in_a_i = static_cast<uint64_t>(x.c.a);
    top->in_g_i = static_cast<uint64_t>(x.c.g) & kSlopeMask;
  }

  FogRtlStats run(const FogSample* s, size_t n, uint16_t* f9) {
    current();
    FogRtlStats st;
    const uint64_t start = cycle;
    size_t next_in = 0, next_out = 0;
    bool in_offered = false;
    HandshakeWatchdog watchdog(cycle);

    while (next_in < n || !top->idle_o) {
      // A valid, once raised, stays up until its handshake.
      if (!in_offered && next_in < n && !rng.chance(env.in_stall)) in_offered = true;
      top->in_valid_i = in_offered;
      if (in_offered) drive(s[next_in]);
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
        if (next_out >= n) throw std::runtime_error("FogUnitRtl: more results than samples");
        f9[next_out++] = static_cast<uint16_t>(top->out_f9_o);
        progress = true;
      }

      top->clk_i = 1;
      top->eval();
      wave.high(cycle);
      ++cycle;
      watchdog.cycle_done(progress, cycle, "FogUnitRtl", "output never ready?");
    }
    if (next_out != n) throw std::runtime_error("FogUnitRtl: fewer results than samples");
    st.cycles = cycle - start;
    return st;
  }

  FogRtlEnv env;
  StallRng rng;
  std::vector<FogSample> scratch;  // process_span's samples, kept to avoid an allocation per span
  uint64_t cycle = 0;
};

FogUnitRtl::FogUnitRtl(const FogRtlEnv& env) : impl_(std::make_unique<Impl>(env)) {}
FogUnitRtl::~FogUnitRtl() = default;

void FogUnitRtl::set_env(const FogRtlEnv& env) {
  impl_->env = env;
  impl_->rng = StallRng(env.seed);
}
const FogRtlEnv& FogUnitRtl::env() const { return impl_->env; }
uint64_t FogUnitRtl::cycles() const { return impl_->cycle; }

FogRtlStats FogUnitRtl::run(const FogSample* s, size_t n, uint16_t* f9) { return impl_->run(s, n, f9); }

void FogUnitRtl::process_span(const core::FogSpan& s, uint16_t* f9, core::FogSpanResult& r) {
  std::vector<FogSample>& v = impl_->scratch;
  v.resize(s.count);
  int64_t pv = s.v, pq = s.q;
  for (uint32_t i = 0; i < s.count; ++i, pv += s.dv, pq += s.dq) v[i] = FogSample{s.c, pv, pq};
  r = core::FogSpanResult{};
  if (v.empty()) return;
  r.cycles = impl_->run(v.data(), v.size(), f9).cycles;
}

void FogUnitRtl::trace_to(const std::string& path) {
  impl_->current();
  impl_->wave.open(impl_->ctx, *impl_->top, path);
}

}  // namespace rg1::rtl
