#include "rtl_model/rtl/setup_rtl.h"

#include <stdexcept>
#include <string>

#include "Vrg1_setup.h"
#include "rtl_model/rtl/sim_env.h"
#include "verilated.h"
#include "rtl_model/rtl/verilated_unit.h"

namespace rg1::rtl {

namespace {

__extension__ typedef unsigned __int128 u128;  // GCC and Clang, as core::i128

constexpr uint32_t kTagMask = 0xFFFF;  // the RTL's TagW = 16
constexpr int kCoordBits = 18;         // rg1_setup_pkg::CoordW
constexpr uint32_t kCoordMask = (1u << kCoordBits) - 1;

int32_t from_coord(uint32_t v) {  // 18-bit two's complement to int32
  return static_cast<int32_t>(v << (32 - kCoordBits)) >> (32 - kCoordBits);
}

void check_input(const core::SetupInput& in, size_t index) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("SetupRtl: triangle " + std::to_string(index) + ": " + what);
  };
  for (int i = 0; i < 3; ++i) {
    if (in.xs[i] < -SetupRtl::kMaxCoord || in.xs[i] > SetupRtl::kMaxCoord || in.ys[i] < -SetupRtl::kMaxCoord ||
        in.ys[i] > SetupRtl::kMaxCoord)
      fail("vertex " + std::to_string(i) + " outside +-(2^17 - 1) in 1/16 px");
    for (int p = 0; p < core::kPlaneCount; ++p)
      if (in.val[p][i] < 0 || in.val[p][i] > SetupRtl::kMaxValue)
        fail("attribute " + std::to_string(p) + " of vertex " + std::to_string(i) + " outside [0, 2^33)");
  }
}

void check_state(const core::SetupState& s) {
  const auto in = [](int v, int hi) { return v >= 0 && v <= hi; };
  if (!in(s.width, 4095) || !in(s.height, 4095))
    throw std::invalid_argument("SetupRtl: viewport outside FB_SIZE's 12-bit fields");
  if (!in(s.scissor.x0, 4095) || !in(s.scissor.y0, 4095) || !in(s.scissor.x1, 8191) || !in(s.scissor.y1, 8191))
    throw std::invalid_argument("SetupRtl: scissor outside SCISSOR_MIN / SCISSOR_MAX's fields");
  if (static_cast<uint8_t>(s.cull) > 3) throw std::invalid_argument("SetupRtl: cull mode outside RENDER_CTRL.CULL");
}

}  // namespace

struct SetupRtl::Impl : VerilatedUnit<Vrg1_setup> {
  explicit Impl(const SetupRtlEnv& e)
      : VerilatedUnit<Vrg1_setup>("setup", [](auto& t) {
          t.in_valid_i = 0;
          t.out_ready_i = 0;
        }), env(e), rng(e.seed) {}

  // The draw's state; it stays on the port for the whole run.
  void state(const core::SetupState& s) {
    top->in_width_i = static_cast<uint16_t>(s.width);
    top->in_height_i = static_cast<uint16_t>(s.height);
    top->in_sc_x0_i = static_cast<uint16_t>(s.scissor.x0);
    top->in_sc_y0_i = static_cast<uint16_t>(s.scissor.y0);
    top->in_sc_x1_i = static_cast<uint16_t>(s.scissor.x1);
    top->in_sc_y1_i = static_cast<uint16_t>(s.scissor.y1);
    top->in_cull_i = static_cast<uint8_t>(s.cull);
  }

  // Puts the triangle on the input port; it stays there until its handshake.
  void offer(const core::SetupInput& in, size_t index) {
    for (int i = 0; i < 3; ++i) {
      top->in_xs_i[i] = static_cast<uint32_t>(in.xs[i]) & kCoordMask;
      top->in_ys_i[i] = static_cast<uint32_t>(in.ys[i]) & kCoordMask;
      for (int p = 0; p < core::kPlaneCount; ++p)
        top->in_val_i[static_cast<size_t>(3 * p + i)] = static_cast<uint64_t>(in.val[p][i]);
    }
    top->in_tag_i = static_cast<uint16_t>(index & kTagMask);
  }

  // The result on the output port, written as setup_fixed() writes it for that outcome.
  core::SetupOutcome take(const core::SetupState& s, const core::SetupInput& in, core::Triangle& t) {
    const auto outcome = static_cast<core::SetupOutcome>(top->out_outcome_o);
    if (outcome == core::SetupOutcome::ZeroArea) return outcome;
    t.front = top->out_front_o;
    if (outcome == core::SetupOutcome::CulledBack) return outcome;
    for (int i = 0; i < 3; ++i) {
      t.x[i] = from_coord(top->out_x_o[i]);
      t.y[i] = from_coord(top->out_y_o[i]);
    }
    t.area2 = static_cast<int64_t>(top->out_area2_o);
    t.bbox.x0 = static_cast<int16_t>(top->out_x0_o);
    t.bbox.y0 = static_cast<int16_t>(top->out_y0_o);
    t.bbox.x1 = static_cast<int16_t>(top->out_x1_o);
    t.bbox.y1 = static_cast<int16_t>(top->out_y1_o);
    if (outcome == core::SetupOutcome::Offscreen) return outcome;
    for (int k = 0; k < 3; ++k) {
      t.A[k] = static_cast<int64_t>(top->out_a_o[k]);
      t.B[k] = static_cast<int64_t>(top->out_b_o[k]);
      t.C[k] = static_cast<int64_t>(top->out_c_o[k]);
      t.bias[k] = (top->out_bias_o >> k) & 1u;
    }
    // Which planes the state uses is the interpolator's business; the RTL computes all seven.
    t.plane_count = s.fog_per_pixel ? core::kPlaneCount : (s.fog_per_vertex ? core::kPlaneFog + 1 : core::kPlaneZ + 1);
    t.plane_first = 0;  // as setup_fixed(): every plane built
    t.fog_dmax = in.fog_dmax;
    for (int p = 0; p < t.plane_count; ++p) {
      core::Plane& pl = t.plane[p];
      pl.nx = static_cast<int64_t>(top->out_nx_o[static_cast<size_t>(p)]);
      pl.ny = static_cast<int64_t>(top->out_ny_o[static_cast<size_t>(p)]);
      const auto& w = top->out_nc_o[static_cast<size_t>(p)];
      u128 nc = 0;
      for (int j = 3; j >= 0; --j) nc = (nc << 32) | w[static_cast<size_t>(j)];
      pl.nc = static_cast<core::i128>(nc);
      pl.dx = static_cast<int64_t>(top->out_dx_o[static_cast<size_t>(p)]);
      pl.dy = static_cast<int64_t>(top->out_dy_o[static_cast<size_t>(p)]);
    }
    return outcome;
  }

  SetupRtlStats run(const core::SetupState& s, const core::SetupInput* in, size_t n, core::SetupOutcome* outcome,
                    core::Triangle* out) {
    check_state(s);
    for (size_t i = 0; i < n; ++i) check_input(in[i], i);
    current();
    state(s);
    SetupRtlStats st;
    const uint64_t start = cycle;
    size_t next_in = 0, next_out = 0;
    bool offered = false;
    HandshakeWatchdog watchdog(cycle);

    while (next_out < n) {
      if (!offered && next_in < n && !rng.chance(env.in_stall)) {
        offer(in[next_in], next_in);
        offered = true;
      }
      top->in_valid_i = offered;
      const bool out_ready = !rng.chance(env.out_stall);
      top->out_ready_i = out_ready;

      top->clk_i = 0;
      top->eval();
      wave.low(cycle);

      bool progress = false;
      if (offered && top->in_ready_o) {
        ++next_in;
        offered = false;
        progress = true;
      }
      if (top->out_valid_o && out_ready) {
        progress = true;
        if (next_out >= next_in || top->out_tag_o != (next_out & kTagMask))
          throw std::runtime_error("SetupRtl: result out of order");
        if (next_out == 0) st.first_result = cycle - start;
        outcome[next_out] = take(s, in[next_out], out[next_out]);
        ++next_out;
      }

      top->clk_i = 1;
      top->eval();
      wave.high(cycle);
      ++cycle;
      watchdog.cycle_done(progress, cycle, "SetupRtl", "environment never ready?");
    }
    top->in_valid_i = 0;
    top->out_ready_i = 0;
    if (!top->idle_o) throw std::runtime_error("SetupRtl: not idle after the last result");
    st.cycles = cycle - start;
    return st;
  }

  SetupRtlEnv env;
  StallRng rng;
  uint64_t cycle = 0;
};

SetupRtl::SetupRtl(const SetupRtlEnv& env) : impl_(std::make_unique<Impl>(env)) {}
SetupRtl::~SetupRtl() = default;

void SetupRtl::set_env(const SetupRtlEnv& env) {
  impl_->env = env;
  impl_->rng = StallRng(env.seed);
}
const SetupRtlEnv& SetupRtl::env() const { return impl_->env; }
uint64_t SetupRtl::cycles() const { return impl_->cycle; }

SetupRtlStats SetupRtl::run(const core::SetupState& s, const core::SetupInput* in, size_t n,
                            core::SetupOutcome* outcome, core::Triangle* out) {
  return impl_->run(s, in, n, outcome, out);
}

core::SetupOutcome SetupRtl::setup(const core::SetupState& s, const core::SetupInput& in, core::Triangle& out) {
  core::SetupOutcome o = core::SetupOutcome::ZeroArea;
  impl_->run(s, &in, 1, &o, &out);
  return o;
}

void SetupRtl::trace_to(const std::string& path) {
  impl_->current();
  impl_->wave.open(impl_->ctx, *impl_->top, path);
}

}  // namespace rg1::rtl
