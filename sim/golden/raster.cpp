#include "sim/golden/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/golden/color.h"
#include "sim/golden/numeric.h"

namespace rg1::golden {

namespace {

int64_t cell_floor(double x, int64_t hi) {
  // Clamped first, so a coordinate far outside the viewport never meets the int conversion.
  return static_cast<int64_t>(std::floor(std::clamp(x, -1.0, static_cast<double>(hi) + 1.0)));
}

}  // namespace

RowSpan row_span(const SetupTriangle& t, const SampleLayer& layer, const FragmentState& fs) {
  int64_t first = 0, last = 0;
  if (fs.spec) {
    // One snap step around the box: a sample there is outside but within the snap error.
    first = ceil_div(t.min_ys - 1 - layer.oy16, 16);
    last = floor_div(t.max_ys + 1 - layer.oy16, 16);
  } else {
    first = cell_floor(t.min_y, layer.ny);
    last = cell_floor(t.max_y, layer.ny);
  }
  // Clamped in 64 bits, so a box far outside the layer converts to an empty span.
  RowSpan r;
  r.first = static_cast<int>(std::clamp<int64_t>(first, 0, layer.ny));
  r.last = static_cast<int>(std::clamp<int64_t>(last, -1, layer.ny - 1));
  return r;
}

namespace {

// The top-left rule for an edge a -> b of a triangle with positive area (y down): a sample on
// the edge belongs to the triangle on an edge going up, or on a horizontal edge going right.
bool top_left(double dx, double dy) { return dy < 0.0 || (dy == 0.0 && dx > 0.0); }

// Perspective-correct weights from screen-space barycentrics: weight_k / w_k, renormalised.
void perspective(const SetupTriangle& t, const double l[3], double q[3]) {
  const double a = l[0] * t.inv_w[0], b = l[1] * t.inv_w[1], c = l[2] * t.inv_w[2];
  const double s = a + b + c;
  q[0] = a / s;
  q[1] = b / s;
  q[2] = c / s;
}

glm::dvec3 mix3(const glm::dvec3 v[3], const double q[3]) { return q[0] * v[0] + q[1] * v[1] + q[2] * v[2]; }

glm::dvec3 phong(const SetupTriangle& t, const FragmentState& fs, const double q[3]) {
  const glm::dvec3 p = mix3(t.world, q);
  const glm::dvec3 n = normalize_or_zero(mix3(t.normal, q));
  return shade(*fs.lighting, *t.material, p, n);
}

// Ideal: the exact distance of the interpolated surface point.
double pixel_fog(const SetupTriangle& t, const FragmentState& fs, const double q[3]) {
  return fog_amount(fs.fog_setup, fog_distance(fs.fog_setup, mix3(t.world, q)));
}

// Spec: the vertices' distances interpolated perspective-correctly, as a fog unit that is fed
// one distance per vertex computes it (docs/arithmetic.md, Fog). For eye |z| that is exact;
// a radial distance is not linear across the triangle, so this is where spec and ideal differ.
double pixel_fog_spec(const SetupTriangle& t, const FragmentState& fs, const double q[3]) {
  double d = 0.0;
  for (int k = 0; k < 3; ++k) d += q[k] * t.dist[k];
  return fog_amount(fs.fog_setup, d);
}

int clamp255(int64_t v) { return static_cast<int>(std::clamp<int64_t>(v, 0, 255)); }

// Spec mode: the 8-bit fragment colour, fogged and passed through the buffer format. `w` are
// the exact edge functions opposite each vertex (they sum to area2).
void spec_color(const SetupTriangle& t, const int64_t w[3], const FragmentState& fs, int i, int j,
                double out[3]) {
  double l[3] = {}, q[3] = {};
  bool have_q = false;
  auto need_q = [&] {
    if (have_q) return;
    const double s = static_cast<double>(t.area2);
    for (int k = 0; k < 3; ++k) l[k] = static_cast<double>(w[k]) / s;
    perspective(t, l, q);
    have_q = true;
  };
  int rgb[3] = {};
  switch (fs.shading) {
    case scene::Shading::Flat:
      for (int ch = 0; ch < 3; ++ch) rgb[ch] = t.flat_rgb8[ch];
      break;
    case scene::Shading::Gouraud:
      for (int ch = 0; ch < 3; ++ch) {
        const i128 num = static_cast<i128>(t.color88[0][ch]) * w[0] +
                         static_cast<i128>(t.color88[1][ch]) * w[1] +
                         static_cast<i128>(t.color88[2][ch]) * w[2];
        rgb[ch] = clamp255(round_plane(num, t.area2));
      }
      break;
    case scene::Shading::Phong: {
      need_q();
      const glm::dvec3 c = phong(t, fs, q);
      for (int ch = 0; ch < 3; ++ch) rgb[ch] = clamp255(round_half_up(c[ch] * 255.0));
      break;
    }
  }
  if (fs.fog) {
    // The fog amount on a 0..256 scale, so the blend is a shift and both ends are exact.
    int64_t f9 = 0;
    if (fs.fog_per_pixel) {
      need_q();
      f9 = round_half_up(pixel_fog_spec(t, fs, q) * 256.0);
    } else {
      const i128 num = static_cast<i128>(t.fog88[0]) * w[0] + static_cast<i128>(t.fog88[1]) * w[1] +
                       static_cast<i128>(t.fog88[2]) * w[2];
      f9 = round_plane(num, t.area2);
    }
    f9 = std::clamp<int64_t>(f9, 0, 256);
    for (int ch = 0; ch < 3; ++ch)
      rgb[ch] = static_cast<int>((rgb[ch] * (256 - f9) + fs.fog_rgb8[ch] * f9 + 128) >> 8);
  }
  if (fs.color565) through_565(rgb, fs.dither, i, j);
  for (int ch = 0; ch < 3; ++ch) out[ch] = rgb[ch];
}

double spec_depth(const SetupTriangle& t, const int64_t w[3], const FragmentState& fs) {
  switch (fs.depth) {
    case DepthStore::Z16:
    case DepthStore::Z24: {
      const i128 num = static_cast<i128>(t.z_fixed[0]) * w[0] + static_cast<i128>(t.z_fixed[1]) * w[1] +
                       static_cast<i128>(t.z_fixed[2]) * w[2];
      const int64_t z = round_plane(num, t.area2);
      return static_cast<double>(std::clamp<int64_t>(z, 0, static_cast<int64_t>(depth_full_scale(fs.depth))));
    }
    case DepthStore::Z32F:
    case DepthStore::Exact: {
      const double z = (t.zw[0] * static_cast<double>(w[0]) + t.zw[1] * static_cast<double>(w[1]) +
                        t.zw[2] * static_cast<double>(w[2])) /
                       static_cast<double>(t.area2);
      return fs.depth == DepthStore::Z32F ? static_cast<double>(static_cast<float>(z)) : z;
    }
  }
  return 0.0;
}

// Ideal mode: perspective-correct everything, no quantisation.
void ideal_color(const SetupTriangle& t, const double l[3], const FragmentState& fs, double out[3]) {
  double q[3];
  perspective(t, l, q);
  glm::dvec3 c(0.0);
  switch (fs.shading) {
    case scene::Shading::Flat: c = t.flat_color; break;
    case scene::Shading::Gouraud: c = mix3(t.color, q); break;
    case scene::Shading::Phong: c = phong(t, fs, q); break;
  }
  if (fs.fog) {
    const double f = fs.fog_per_pixel ? pixel_fog(t, fs, q)
                                      : clamp01(q[0] * t.fog[0] + q[1] * t.fog[1] + q[2] * t.fog[2]);
    const glm::dvec3 fc(clamp01(fs.fog_setup.color.x), clamp01(fs.fog_setup.color.y),
                        clamp01(fs.fog_setup.color.z));
    c = (1.0 - f) * c + f * fc;
  }
  for (int ch = 0; ch < 3; ++ch) out[ch] = clamp01(c[ch]);
}

// Marks the sample uncertain, keeping in edge_z the candidate depth hardest to beat.
void mark_edge(size_t idx, double z, const FragmentState& fs, LayerBuffers& buf) {
  if (!buf.edge[idx]) {
    buf.edge[idx] = 1;
    buf.edge_z[idx] = z;
    return;
  }
  switch (fs.depth_func) {
    case scene::DepthFunc::Less:
    case scene::DepthFunc::LessEqual: buf.edge_z[idx] = std::min(buf.edge_z[idx], z); break;
    case scene::DepthFunc::Greater:
    case scene::DepthFunc::GreaterEqual: buf.edge_z[idx] = std::max(buf.edge_z[idx], z); break;
    default: buf.edge_z[idx] = std::numeric_limits<double>::quiet_NaN(); break;  // nothing beats it
  }
}

// Whether the chip may have stored a fragment of depth z at a sample where the golden's depth
// buffer holds `stored` (it drew the fragment only if it passes there).
bool could_be_drawn(const FragmentState& fs, double z, double stored) {
  return !fs.depth_test || depth_passes(fs.depth_func, z, stored);
}

// A fragment written at the sample: a certain one settles an earlier uncertain edge when it
// would have won against that edge's fragment too (with depth writes on; otherwise the edge
// left no depth behind and the write settles it anyway); an uncertain one marks the sample.
void settle_edge(size_t idx, double z, const FragmentState& fs, LayerBuffers& buf, bool uncertain) {
  if (buf.edge.empty()) return;
  if (uncertain) {
    mark_edge(idx, z, fs, buf);
    return;
  }
  if (buf.edge[idx] && (!fs.depth_test || !fs.depth_write || depth_passes(fs.depth_func, z, buf.edge_z[idx]))) buf.edge[idx] = 0;
}

// The depth test and the writes shared by both modes; `color` computes the colour only for a
// fragment that passes. `uncertain`: the sample is within the snap error of one of the
// triangle's edges (spec mode), so the chip may or may not draw it.
template <typename ColorFn>
void fragment(size_t idx, double z, const FragmentState& fs, LayerBuffers& buf, Counts& counts,
              bool uncertain, ColorFn color) {
  ++counts.samples_covered;
  const bool tie = fs.z_tolerance > 0 && fs.track_surface && !std::isnan(buf.surface_z[idx]) &&
                   std::fabs(z - buf.depth[idx]) <= fs.z_tolerance;
  if (fs.depth_test) {
    if (!depth_passes(fs.depth_func, z, buf.depth[idx])) {
      if (tie) buf.ambiguous[idx] = 1;  // the stored surface won by rounding
      return;
    }
  }
  settle_edge(idx, z, fs, buf, uncertain);
  if (fs.depth_test && fs.depth_write) buf.depth[idx] = z;
  color(&buf.color[idx * 3]);
  if (fs.track_surface) {
    buf.ambiguous[idx] = tie ? 1 : 0;  // a clear winner settles the pixel, whatever came before
    buf.surface_z[idx] = z / depth_full_scale(fs.depth);
  }
  ++counts.pixels_drawn;
}

// The snap error of an edge (a, b) at sample p, in units of E: moving a and b by up to one
// 1/16-pixel step in x and y each changes E_ab(p) = u.x*r.y - u.y*r.x (u = b - a, r = p - a) by
// at most |u|_1 + 2|r|_1 + 4, with r taken from the nearer end (E is the same from either).
int64_t snap_slack(int64_t ux, int64_t uy, int64_t rax, int64_t ray, int64_t rbx, int64_t rby) {
  const int64_t ra = std::llabs(rax) + std::llabs(ray), rb = std::llabs(rbx) + std::llabs(rby);
  return std::llabs(ux) + std::llabs(uy) + 2 * std::min(ra, rb) + 4;
}

void raster_spec(const SetupTriangle& t, const SampleLayer& layer, const FragmentState& fs,
                 LayerBuffers& buf, Counts& counts, int j0, int j1) {
  const int64_t ox = layer.ox16, oy = layer.oy16;
  // One snap step around the box: a sample there is outside but within the snap error.
  const int64_t i_lo = std::max<int64_t>(0, ceil_div(t.min_xs - 1 - ox, 16));
  const int64_t i_hi = std::min<int64_t>(layer.nx - 1, floor_div(t.max_xs + 1 - ox, 16));
  const RowSpan rows = row_span(t, layer, fs);
  const int64_t j_lo = std::max<int64_t>(j0, rows.first), j_hi = std::min<int64_t>(j1 - 1, rows.last);
  if (i_lo > i_hi || j_lo > j_hi) return;

  int64_t ea[3], eb[3], bias[3], xa[3], ya[3];
  for (int k = 0; k < 3; ++k) {
    const int n = (k + 1) % 3;
    xa[k] = t.xs[k];
    ya[k] = t.ys[k];
    ea[k] = -(t.ys[n] - t.ys[k]);
    eb[k] = t.xs[n] - t.xs[k];
    bias[k] = top_left(static_cast<double>(eb[k]), static_cast<double>(-ea[k])) ? 0 : -1;
  }
  const bool mark = !buf.edge.empty();
  for (int64_t j = j_lo; j <= j_hi; ++j) {
    const int64_t py = 16 * j + oy;
    for (int64_t i = i_lo; i <= i_hi; ++i) {
      const int64_t px = 16 * i + ox;
      int64_t e[3];
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        e[k] = ea[k] * (px - xa[k]) + eb[k] * (py - ya[k]);
        inside = inside && e[k] + bias[k] >= 0;
      }
      bool uncertain = false;
      if (mark) {
        bool near_all = true, near_one = false;
        for (int k = 0; k < 3; ++k) {
          const int n = (k + 1) % 3;
          const int64_t slack = snap_slack(eb[k], -ea[k], px - xa[k], py - ya[k], px - xa[n], py - ya[n]);
          near_all = near_all && e[k] >= -slack;
          near_one = near_one || std::llabs(e[k]) <= slack;
        }
        uncertain = near_all && near_one;
      }
      if (!inside && !uncertain) continue;
      const int64_t w[3] = {e[1], e[2], e[0]};  // each vertex weighs by the edge opposite it
      const size_t idx = static_cast<size_t>((j - buf.j_base) * layer.nx + i);
      const double z = spec_depth(t, w, fs);
      if (!inside) {
        // Outside here, inside on the chip if a vertex snapped one step the other way.
        if (could_be_drawn(fs, z, buf.depth[idx])) mark_edge(idx, z, fs, buf);
        continue;
      }
      fragment(idx, z, fs, buf, counts, uncertain, [&](double* out) {
        spec_color(t, w, fs, static_cast<int>(i), static_cast<int>(j), out);
      });
    }
  }
}

void raster_ideal(const SetupTriangle& t, const SampleLayer& layer, const FragmentState& fs,
                  LayerBuffers& buf, Counts& counts, int j0, int j1) {
  const int64_t i_lo = std::max<int64_t>(0, cell_floor(t.min_x, layer.nx));
  const int64_t i_hi = std::min<int64_t>(layer.nx - 1, cell_floor(t.max_x, layer.nx));
  const RowSpan rows = row_span(t, layer, fs);
  const int64_t j_lo = std::max<int64_t>(j0, rows.first), j_hi = std::min<int64_t>(j1 - 1, rows.last);
  if (i_lo > i_hi || j_lo > j_hi) return;

  double ea[3], eb[3];
  bool tl[3];
  for (int k = 0; k < 3; ++k) {
    const int n = (k + 1) % 3;
    ea[k] = -(t.yw[n] - t.yw[k]);
    eb[k] = t.xw[n] - t.xw[k];
    tl[k] = top_left(eb[k], -ea[k]);
  }
  const bool table = !buf.position.empty();
  for (int64_t j = j_lo; j <= j_hi; ++j) {
    for (int64_t i = i_lo; i <= i_hi; ++i) {
      const glm::dvec2 p = table ? buf.position[static_cast<size_t>((j - buf.j_base) * layer.nx + i)]
                                 : sample_position(layer, static_cast<int>(i), static_cast<int>(j));
      double e[3];
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        e[k] = ea[k] * (p.x - t.xw[k]) + eb[k] * (p.y - t.yw[k]);
        inside = inside && (e[k] > 0.0 || (e[k] == 0.0 && tl[k]));
      }
      if (!inside) continue;
      // Barycentrics from the three edge values themselves: they are >= 0 here, so the
      // weights stay in [0, 1] however thin the triangle (a sliver's area can round to far
      // less than its edge values).
      const double s = e[0] + e[1] + e[2];
      double l[3] = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
      if (s > 0.0) {
        l[0] = e[1] / s;
        l[1] = e[2] / s;
        l[2] = e[0] / s;
      }
      const double zw = l[0] * t.zw[0] + l[1] * t.zw[1] + l[2] * t.zw[2];
      const double z = fs.depth == DepthStore::Exact ? zw : depth_quantise(fs.depth, zw);
      const size_t idx = static_cast<size_t>((j - buf.j_base) * layer.nx + i);
      fragment(idx, z, fs, buf, counts, false, [&](double* out) { ideal_color(t, l, fs, out); });
    }
  }
}

}  // namespace

void size_layer(const SampleLayer& layer, const FragmentState& fs, LayerBuffers& buf) {
  size_band(layer, fs, 0, layer.ny, buf);
}

void size_band(const SampleLayer& layer, const FragmentState& fs, int j0, int j1, LayerBuffers& buf) {
  buf.nx = layer.nx;
  buf.ny = layer.ny;
  buf.j_base = j0;
  const size_t n = static_cast<size_t>(layer.nx) * static_cast<size_t>(std::max(0, j1 - j0));
  buf.color.resize(n * 3);
  buf.depth.resize(n);
  buf.surface_z.resize(fs.track_surface ? n : 0);
  buf.ambiguous.resize(fs.track_surface ? n : 0);
  buf.edge.resize(fs.spec ? n : 0);
  buf.edge_z.resize(fs.spec ? n : 0);
}

void clear_rows(const FragmentState& fs, const glm::dvec3& clear_color, double clear_depth, LayerBuffers& buf,
                int j0, int j1) {
  const size_t nx = static_cast<size_t>(buf.nx);
  const size_t s0 = static_cast<size_t>(j0 - buf.j_base) * nx, s1 = static_cast<size_t>(j1 - buf.j_base) * nx;
  std::fill(buf.depth.begin() + s0, buf.depth.begin() + s1, depth_clear_value(fs.depth, clear_depth));
  if (fs.track_surface) {
    std::fill(buf.surface_z.begin() + s0, buf.surface_z.begin() + s1, std::numeric_limits<double>::quiet_NaN());
    std::fill(buf.ambiguous.begin() + s0, buf.ambiguous.begin() + s1, 0);
  }
  if (fs.spec) {
    std::fill(buf.edge.begin() + s0, buf.edge.begin() + s1, 0);
    std::fill(buf.edge_z.begin() + s0, buf.edge_z.begin() + s1, 0.0);
  }
  double rgb[3];
  if (!fs.spec) {
    for (int ch = 0; ch < 3; ++ch) rgb[ch] = clamp01(clear_color[ch]);
  } else {
    // The clear is a constant fill of one buffer word (the CLEAR_COLOR register in 8 bits,
    // converted once), so it is not dithered.
    int q[3];
    for (int ch = 0; ch < 3; ++ch) q[ch] = static_cast<int>(round_half_up(clamp01(clear_color[ch]) * 255.0));
    if (fs.color565) through_565(q, false, 0, 0);
    for (int ch = 0; ch < 3; ++ch) rgb[ch] = q[ch];
  }
  for (size_t s = s0; s < s1; ++s)
    for (int ch = 0; ch < 3; ++ch) buf.color[s * 3 + ch] = rgb[ch];
}

void fill_positions(const SampleLayer& layer, const FragmentState& fs, LayerBuffers& buf, int j0, int j1) {
  if (fs.spec || !layer.stratified) {
    buf.position.clear();
    return;
  }
  const size_t nx = static_cast<size_t>(buf.nx);
  buf.position.resize(static_cast<size_t>(j1 - buf.j_base) * nx);
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i < buf.nx; ++i)
      buf.position[static_cast<size_t>(j - buf.j_base) * nx + static_cast<size_t>(i)] = sample_position(layer, i, j);
}

void clear_layer(const SampleLayer& layer, const FragmentState& fs, const glm::dvec3& clear_color,
                 double clear_depth, LayerBuffers& buf) {
  size_layer(layer, fs, buf);
  clear_rows(fs, clear_color, clear_depth, buf, 0, layer.ny);
}

void rasterize(const SetupTriangle& t, const SampleLayer& layer, const FragmentState& fs,
               LayerBuffers& buf, Counts& counts, int j0, int j1) {
  if (fs.spec)
    raster_spec(t, layer, fs, buf, counts, j0, j1);
  else
    raster_ideal(t, layer, fs, buf, counts, j0, j1);
}

void rasterize(const SetupTriangle& t, const SampleLayer& layer, const FragmentState& fs,
               LayerBuffers& buf, Counts& counts) {
  rasterize(t, layer, fs, buf, counts, 0, layer.ny);
}

}  // namespace rg1::golden
