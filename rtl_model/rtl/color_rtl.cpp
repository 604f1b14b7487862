#include "rtl_model/rtl/color_rtl.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "rtl_model/rtl/sim_env.h"

#include "Vrg1_color.h"
#include "verilated.h"
#include "rtl_model/rtl/verilated_unit.h"

namespace rg1::rtl {

struct ColorUnitRtl::Impl : VerilatedUnit<Vrg1_color> {
  explicit Impl(const ColorRtlEnv& e)
      : VerilatedUnit<Vrg1_color>("color", [](auto& t) {
          t.in_valid_i = 0;
          t.mem_wr_ready_i = 0;
          t.cnt_clear_i = 0;
        }), env(e), rng(e.seed) {}

  void drive(const ColorSample& x) {
    top->in_addr_i = x.addr;
    top->in_rgb_i = x.rgb & 0xFFFFFFu;
    top->in_fog_i = static_cast<uint16_t>(std::min<uint32_t>(x.fog, 511));  // 9 bits; 257..511 saturate in the RTL
    top->in_fog_rgb_i = x.fog_rgb & 0xFFFFFFu;
    // Two's complement in the port's 9 bits; beyond +-255 every channel saturates anyway.
    top->in_bias_i = static_cast<uint16_t>(static_cast<uint32_t>(std::clamp(x.bias, -255, 255)) & 0x1FFu);
    top->in_format_i = x.rgb565 ? 1 : 0;
    top->in_dither_i = x.dither;
    top->in_x_i = x.x & 3u;
    top->in_y_i = x.y & 3u;
  }

  ColorRtlStats run(const ColorSample* s, size_t n, core::VideoMemory& mem) {
    current();
    ColorRtlStats st;
    const uint64_t start = cycle;
    const uint32_t written0 = top->cnt_written_o;
    size_t next_in = 0;
    bool in_offered = false;
    HandshakeWatchdog watchdog(cycle);

    while (next_in < n || !top->idle_o) {
      // Drive this cycle's inputs. A valid, once raised, stays up until its handshake.
      if (!in_offered && next_in < n && !rng.chance(env.in_stall)) in_offered = true;
      top->in_valid_i = in_offered;
      if (in_offered) drive(s[next_in]);
      writes.drive(*top, rng, env.wr_stall);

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
      progress |= writes.handshake(*top, mem, st.mem_writes);

      top->clk_i = 1;
      top->eval();
      wave.high(cycle);
      ++cycle;
      watchdog.cycle_done(progress, cycle, "ColorUnitRtl", "memory never ready?");
    }
    st.cycles = cycle - start;
    st.written = top->cnt_written_o - written0;
    return st;
  }

  ColorRtlEnv env;
  StallRng rng;
  WritePort writes;
  std::vector<ColorSample> scratch;  // process_span's samples, kept to avoid an allocation per span
  uint64_t cycle = 0;
};

ColorUnitRtl::ColorUnitRtl(const ColorRtlEnv& env) : impl_(std::make_unique<Impl>(env)) {}
ColorUnitRtl::~ColorUnitRtl() = default;

void ColorUnitRtl::set_env(const ColorRtlEnv& env) {
  impl_->env = env;
  impl_->rng = StallRng(env.seed);
}
const ColorRtlEnv& ColorUnitRtl::env() const { return impl_->env; }
uint64_t ColorUnitRtl::cycles() const { return impl_->cycle; }

ColorRtlStats ColorUnitRtl::run(const ColorSample* s, size_t n, core::VideoMemory& mem) {
  return impl_->run(s, n, mem);
}

bool ColorUnitRtl::process_span(const core::ColorSpan& s, core::VideoMemory& mem, core::ColorSpanResult& r) {
  const uint32_t cb = core::color_bytes(s.rgb565);
  r = core::ColorSpanResult{};
  if (s.addr % cb != 0 || !mem.contains(s.addr, s.count * cb)) return false;
  std::vector<ColorSample>& v = impl_->scratch;
  v.clear();
  const uint32_t fog_rgb = uint32_t{s.fog_rgb[0]} | uint32_t{s.fog_rgb[1]} << 8 | uint32_t{s.fog_rgb[2]} << 16;
  const uint8_t y = static_cast<uint8_t>(s.y & 3);
  for (uint32_t i = 0; i < s.count; ++i) {
    if (!s.pass[i]) continue;
    ColorSample x;
    x.addr = s.addr + i * cb;
    x.rgb = s.rgb[i];
    x.fog = s.fog ? s.fog[i] : 0;  // fog off is amount 0: the blend returns the colour
    x.fog_rgb = fog_rgb;
    x.bias = s.bias_lsb;
    x.rgb565 = s.rgb565;
    x.dither = s.dither;
    x.x = static_cast<uint8_t>((s.x0 + static_cast<int>(i)) & 3);
    x.y = y;
    v.push_back(x);
  }
  if (v.empty()) return true;
  const ColorRtlStats st = impl_->run(v.data(), v.size(), mem);
  r.written = st.written;
  r.cycles = st.cycles;
  r.mem_writes = st.mem_writes;
  return true;
}

void ColorUnitRtl::trace_to(const std::string& path) {
  impl_->current();
  impl_->wave.open(impl_->ctx, *impl_->top, path);
}

}  // namespace rg1::rtl
