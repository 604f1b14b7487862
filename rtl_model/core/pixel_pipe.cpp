#include "rtl_model/core/pixel_pipe.h"

#include <algorithm>
#include <cstring>

#include "rtl_model/core/color.h"

namespace rg1::core {

using regs::Counter;

namespace {

enum class FogPath { kNone, kVertex, kPixel };

// The interpolator's colour and fog outputs along a span, specialised on the fog path, so a
// scene without fog steps no fog planes: the software image of "a disabled unit costs nothing".
template <FogPath kFog>
class ColorStepper {
 public:
  ColorStepper(const Span& s, const Triangle& t, const PixelState& ps) : t_(t) {
    // A flat triangle's colour planes are not built (setup_triangle()): its colour is constant.
    if (t.plane_first <= kPlaneR) {
      dr_ = t.plane[kPlaneR].dx;
      dg_ = t.plane[kPlaneG].dx;
      db_ = t.plane[kPlaneB].dx;
    }
    r_ = s.start[kPlaneR];
    g_ = s.start[kPlaneG];
    b_ = s.start[kPlaneB];
    if constexpr (kFog == FogPath::kVertex) f_ = s.start[kPlaneFog];
    if constexpr (kFog == FogPath::kPixel) {
      q_ = s.start[kPlaneQ];
      dq_ = s.start[kPlaneDQ];
      // Setup's per-triangle constants; cheap enough to form per span.
      coeffs_ = fog_coeffs(ps.fog_kind, true, ps.fog_start, ps.fog_end, ps.fog_density, t.fog_dmax);
    }
  }
  // This sample's 8-bit colour, R | G << 8 | B << 16.
  uint32_t rgb() const { return color_from_plane(r_) | color_from_plane(g_) << 8 | color_from_plane(b_) << 16; }
  // This sample's fog amount f9 in 1/256 steps, 0..256.
  uint32_t fog() const {
    if constexpr (kFog == FogPath::kPixel) return fog_f9(coeffs_, dq_, q_);
    if constexpr (kFog == FogPath::kVertex) return fog_f9_vertex(f_);
    return 0;
  }
  void step() {
    r_ += dr_;
    g_ += dg_;
    b_ += db_;
    if constexpr (kFog == FogPath::kVertex) f_ += t_.plane[kPlaneFog].dx;
    if constexpr (kFog == FogPath::kPixel) {
      q_ += t_.plane[kPlaneQ].dx;
      dq_ += t_.plane[kPlaneDQ].dx;
    }
  }

 private:
  const Triangle& t_;
  FogCoeffs coeffs_;
  int64_t r_ = 0, g_ = 0, b_ = 0, f_ = 0, q_ = 0, dq_ = 0;
  int64_t dr_ = 0, dg_ = 0, db_ = 0;
};

// The colour half of a span with the C++ core, fused with the stepping and specialised on the
// state that changes per pixel work (fog, colour format, fault bias). The arithmetic is
// color_unit.h's, so it writes what ColorUnitCore writes. Returns the samples written.
template <FogPath kFog, bool kRgb565, bool kBias>
uint32_t color_span(const Span& s, const Triangle& t, const PixelState& ps, const uint8_t* pass, uint8_t* crow,
                    uint32_t n) {
  ColorStepper<kFog> st(s, t, ps);
  uint32_t written = 0;
  for (uint32_t i = 0; i < n; ++i, st.step()) {
    if (!pass[i]) continue;
    const uint32_t rgb = st.rgb();
    uint32_t c[3] = {rgb & 0xFFu, (rgb >> 8) & 0xFFu, rgb >> 16};
    if constexpr (kFog != FogPath::kNone) {
      const uint32_t a = st.fog();
      for (int k = 0; k < 3; ++k) c[k] = fog_blend(c[k], ps.fog_rgb[k], a);
    }
    if constexpr (kBias) {
      for (uint32_t& ch : c) ch = bias_channel(ch, ps.color_bias_lsb);
    }
    if constexpr (kRgb565) {
      const uint16_t p = pack565(c[0], c[1], c[2], ps.dither, s.x0 + static_cast<int>(i), s.y);
      std::memcpy(crow + i * 2, &p, 2);
    } else {
      const uint32_t p = pack8888(c[0], c[1], c[2]);
      std::memcpy(crow + i * 4, &p, 4);
    }
    ++written;
  }
  return written;
}

template <FogPath kFog>
uint32_t color_span_fog(const Span& s, const Triangle& t, const PixelState& ps, const uint8_t* pass, uint8_t* crow,
                        uint32_t n) {
  const bool bias = ps.color_bias_lsb != 0;
  if (ps.rgb565) return bias ? color_span<kFog, true, true>(s, t, ps, pass, crow, n) : color_span<kFog, true, false>(s, t, ps, pass, crow, n);
  return bias ? color_span<kFog, false, true>(s, t, ps, pass, crow, n) : color_span<kFog, false, false>(s, t, ps, pass, crow, n);
}

// The interpolator's outputs for an installed colour unit (the RTL): every sample's colour and,
// with fog, its amount, into the arrays the unit reads.
template <FogPath kFog>
void color_inputs(const Span& s, const Triangle& t, const PixelState& ps, uint32_t n, uint32_t* rgb, uint16_t* fog) {
  ColorStepper<kFog> st(s, t, ps);
  for (uint32_t i = 0; i < n; ++i, st.step()) {
    rgb[i] = st.rgb();
    if constexpr (kFog != FogPath::kNone) fog[i] = static_cast<uint16_t>(st.fog());
  }
}

// The span's fog amounts through an installed FogUnit: every sample of the span, since the fog
// unit works beside Z, before it is known which samples pass.
void fog_span_unit(const Span& s, const Triangle& t, const PixelState& ps, uint32_t n, uint16_t* fog) {
  FogSpan fs;
  fs.count = n;
  fs.c = fog_coeffs(ps.fog_kind, ps.fog_per_pixel, ps.fog_start, ps.fog_end, ps.fog_density, t.fog_dmax);
  const int v = ps.fog_per_pixel ? kPlaneDQ : kPlaneFog;
  fs.v = s.start[v];
  fs.dv = t.plane[v].dx;
  if (ps.fog_per_pixel) {
    fs.q = s.start[kPlaneQ];
    fs.dq = t.plane[kPlaneQ].dx;
  }
  FogSpanResult r;
  ps.units.fog->process_span(fs, fog, r);
}

// The colour half through the installed units (the C++ colour core when only the fog unit is
// installed). False when the colour unit refuses the row.
bool color_span_unit(const Span& s, const Triangle& t, const PixelState& ps, const uint8_t* pass, uint32_t caddr,
                     uint32_t n, VideoMemory& mem, uint32_t& written) {
  uint32_t rgb[kMaxSpan];
  uint16_t fog[kMaxSpan];
  if (!ps.fog || ps.units.fog) {
    color_inputs<FogPath::kNone>(s, t, ps, n, rgb, fog);
    if (ps.fog) fog_span_unit(s, t, ps, n, fog);
  } else if (ps.fog_per_pixel) {
    color_inputs<FogPath::kPixel>(s, t, ps, n, rgb, fog);
  } else {
    color_inputs<FogPath::kVertex>(s, t, ps, n, rgb, fog);
  }
  ColorSpan cs;
  cs.addr = caddr;
  cs.count = n;
  cs.x0 = s.x0;
  cs.y = s.y;
  cs.pass = pass;
  cs.rgb = rgb;
  cs.fog = ps.fog ? fog : nullptr;
  cs.rgb565 = ps.rgb565;
  cs.dither = ps.dither;
  for (int k = 0; k < 3; ++k) cs.fog_rgb[k] = ps.fog_rgb[k];
  cs.bias_lsb = ps.color_bias_lsb;
  ColorSpanResult r;
  static ColorUnitCore core_color;
  ColorUnit& cu = ps.units.color ? *ps.units.color : core_color;
  if (!cu.process_span(cs, mem, r)) return false;
  written = r.written;
  return true;
}

}  // namespace

bool shade_span_reference(const Span& s, const Triangle& t, const PixelState& ps, VideoMemory& mem, Counters& cnt) {
  const uint32_t n = static_cast<uint32_t>(s.x1 - s.x0);
  const uint32_t zb = depth_bytes(ps.z24), cb = color_bytes(ps.rgb565);
  const uint32_t zaddr = ps.depth_base + static_cast<uint32_t>(s.y) * ps.depth_pitch + static_cast<uint32_t>(s.x0) * zb;
  const uint32_t caddr = ps.color_base + static_cast<uint32_t>(s.y) * ps.color_pitch + static_cast<uint32_t>(s.x0) * cb;
  const bool need_z = ps.depth_test || ps.depth_write;
  if (n > kMaxSpan || (need_z && !mem.contains(zaddr, n * zb)) || !mem.contains(caddr, n * cb)) return false;

  // The Z unit decides which samples go on; the C++ core or its RTL twin (ps.units.zunit).
  uint8_t pass[kMaxSpan];
  ZSpanResult zr;
  if (need_z) {
    static ZUnitCore core_zunit;
    ZUnit& zu = ps.units.zunit ? *ps.units.zunit : core_zunit;
    const ZSpan zs{zaddr, n, s.start[kPlaneZ], t.plane[kPlaneZ].dx, ps.depth_func, ps.depth_test, ps.depth_write, ps.z24};
    if (!zu.process_span(zs, mem, pass, zr)) return false;
  } else {
    std::memset(pass, 1, n);
  }
  uint32_t written = 0;
  uint8_t* crow = mem.raw(caddr);
  if (ps.units.color || (ps.fog && ps.units.fog)) {
    // Z has already written: a colour unit refusing the row is a fault, as a bad Z row is.
    if (!color_span_unit(s, t, ps, pass, caddr, n, mem, written)) return false;
  } else if (!ps.fog) {
    written = color_span_fog<FogPath::kNone>(s, t, ps, pass, crow, n);
  } else if (ps.fog_per_pixel) {
    written = color_span_fog<FogPath::kPixel>(s, t, ps, pass, crow, n);
  } else {
    written = color_span_fog<FogPath::kVertex>(s, t, ps, pass, crow, n);
  }
  cnt.add(Counter::SAMPLES_RASTERIZED, n);
  cnt.add(Counter::Z_FAILED, zr.z_failed);
  cnt.add(Counter::Z_WRITES, zr.z_writes);
  cnt.add(Counter::SAMPLES_WRITTEN, written);
  cnt.add(Counter::SPANS);
  return true;
}

}  // namespace rg1::core
