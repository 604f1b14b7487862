// The golden model's pipeline: vertex processing, clipping, setup, then one pass of the sample
// loops per sample layer, accumulated into the resolve.
#include "sim/golden/golden.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "sim/compare/parallel.h"
#include "sim/golden/clip.h"
#include "sim/golden/fog.h"
#include "sim/golden/lighting.h"
#include "sim/golden/numeric.h"
#include "sim/golden/raster.h"
#include "sim/golden/resolve.h"
#include "sim/golden/samples.h"
#include "sim/golden/setup.h"

namespace rg1::golden {

namespace {

DepthStore store_of(scene::DepthFormat f) {
  switch (f) {
    case scene::DepthFormat::Z16: return DepthStore::Z16;
    case scene::DepthFormat::Z24: return DepthStore::Z24;
    case scene::DepthFormat::Z32F: return DepthStore::Z32F;
  }
  return DepthStore::Z16;
}

// The state both the vertex stage and the sample loops read, after the Options' overrides.
struct Effective {
  bool spec = true;
  scene::Shading shading = scene::Shading::Gouraud;
  bool fog = false;
  bool fog_per_pixel = false;
  DepthStore depth = DepthStore::Z16;
  bool color565 = false;
  bool dither = false;
  bool aa_resolves = false;  // Spec: a supersampling mode, so a resolve pass writes the pixels
  SamplePattern pattern;
};

Effective effective_state(const scene::Scene& s, const Options& opt, int w, int h) {
  Effective e;
  e.spec = opt.mode == Mode::Spec;
  e.shading = opt.shading.value_or(s.state.shading);
  e.fog = s.fog.mode != scene::FogMode::Off;
  e.fog_per_pixel = opt.fog_per_pixel.value_or(s.fog.per_pixel);
  e.dither = opt.dither.value_or(s.state.dither);
  if (e.spec) {
    e.depth = store_of(opt.depth.value_or(s.state.depth_format));
    e.color565 = opt.color.value_or(s.state.color_format) == scene::ColorFormat::RGB565;
    const scene::AAMode aa = opt.aa.value_or(s.state.aa);
    e.aa_resolves = aa != scene::AAMode::None;
    e.pattern = make_pattern(aa, s.state.jitter, w, h);
  } else {
    e.depth = opt.depth ? store_of(*opt.depth) : DepthStore::Exact;
    e.color565 = opt.color && *opt.color == scene::ColorFormat::RGB565;
    e.pattern = opt.aa ? make_pattern(*opt.aa, s.state.jitter, w, h)
                       : make_stratified(opt.ideal_samples_per_axis, w, h);
  }
  return e;
}

glm::dmat4 binary32_entries(glm::dmat4 m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = static_cast<double>(static_cast<float>(m[c][r]));
  return m;
}

// Transforms, lights and fogs the vertices of every object, clips and sets up its triangles.
std::vector<SetupTriangle> geometry(const scene::Scene& s, const FrameMatrices& m, const Effective& e,
                                    const LightingSetup& lighting, const FogSetup& fog, int w, int h,
                                    Counts& counts) {
  SetupParams sp;
  sp.spec = e.spec;
  sp.width = w;
  sp.height = h;
  sp.cull = s.state.cull;
  sp.depth = e.depth;

  std::vector<SetupTriangle> tris;
  std::vector<ClipVertex> verts;
  for (size_t k = 0; k < s.objects.size(); ++k) {
    const scene::Object& obj = s.objects[k];
    if (obj.mesh >= s.meshes.size()) continue;
    const scene::Mesh& mesh = s.meshes[obj.mesh];
    const glm::dmat4 model = k < m.model.size() ? m.model[k] : glm::dmat4(1.0);
    // Spec mode positions vertices with the matrices the chip's registers hold: view * model and
    // the projection, each entry rounded to binary32 (contract, "position path"). The rounding
    // of the projection is not benign: with near/far = 1e-4..1e-5 it moves the far plane by
    // a few tenths of a percent.
    const glm::dmat4 mv = e.spec ? binary32_entries(m.view * model) : m.view * model;
    const glm::dmat4 proj = e.spec ? binary32_entries(m.projection) : m.projection;
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(model)));

    verts.assign(mesh.positions.size(), ClipVertex{});
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      ClipVertex& v = verts[i];
      const glm::dvec4 p(mesh.positions[i], 1.0);
      v.world = glm::dvec3(model * p);
      v.clip = proj * (mv * p);
      const glm::dvec3 n = i < mesh.normals.size() ? mesh.normals[i] : glm::dvec3(0.0);
      v.normal = normalize_or_zero(normal_matrix * n);
      if (e.shading != scene::Shading::Phong) v.color = shade(lighting, obj.material, v.world, v.normal);
      if (e.fog) v.dist = fog_distance(fog, v.world);
      if (e.fog && !e.fog_per_pixel) v.fog = fog_amount(fog, v.dist);
    }

    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      ++counts.triangles_in;
      const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
      if (i0 >= verts.size() || i1 >= verts.size() || i2 >= verts.size()) {
        ++counts.nonfinite;  // the loader rejects these; a hand-built scene gets nothing drawn
        continue;
      }
      ClipPolygon poly;
      const ClipOutcome outcome = clip_triangle(verts[i0], verts[i1], verts[i2], w, h, poly);
      if (outcome == ClipOutcome::NonFinite) {
        ++counts.nonfinite;
        continue;
      }
      if (outcome == ClipOutcome::Rejected) {
        ++counts.clip_rejected;
        continue;
      }
      if (outcome == ClipOutcome::Clipped) ++counts.clipped;
      const glm::dvec3 provoking = verts[i0].color;
      for (int q = 1; q + 1 < poly.n; ++q) {
        ++counts.setup_triangles;
        SetupTriangle st;
        switch (setup_triangle(poly.v[0], poly.v[q], poly.v[q + 1], sp, st)) {
          case SetupStatus::Culled: ++counts.back; continue;
          case SetupStatus::ZeroArea: ++counts.zero_area; continue;
          case SetupStatus::Offscreen: ++counts.offscreen; continue;
          case SetupStatus::Ok: break;
        }
        st.flat_color = provoking;
        for (int ch = 0; ch < 3; ++ch)
          st.flat_rgb8[ch] = static_cast<int>(round_plane(quantise_88(provoking[ch]), 1));
        st.material = &obj.material;
        tris.push_back(st);
      }
    }
  }
  counts.rasterized = static_cast<int64_t>(tris.size());
  return tris;
}

// ORs a finished layer's uncertain samples into the pixels of rows [y0, y1) that read them (a
// quincunx corner sample is read by its pixel and the left and upper neighbours): each pixel
// gathers from the samples it reads, so bands of rows never write each other's pixels.
void collect_edges(const SampleLayer& layer, const LayerBuffers& buf, int w, std::vector<uint8_t>& edge, int y0,
                   int y1) {
  if (buf.edge.empty()) return;
  const int reach = layer.corner_splat ? 1 : 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t any = 0;
      for (int j = y; j <= y + reach && j < buf.ny; ++j)
        for (int i = x; i <= x + reach && i < buf.nx; ++i)
          any |= buf.edge[static_cast<size_t>(j) * static_cast<size_t>(buf.nx) + static_cast<size_t>(i)];
      if (any) edge[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)] = 1;
    }
  }
}

// Rows per band: small enough that two threads balance over a frame whose drawing sits in a
// few rows, large enough that each band's pass over the triangle list is noise.
constexpr int kBandRows = 8;

}  // namespace

Result render(const scene::Scene& s, const Options& opt, const FrameMatrices& m) {
  const auto t0 = std::chrono::steady_clock::now();
  Result r;
  const int w = s.viewport.width, h = s.viewport.height;
  if (w <= 0 || h <= 0) return r;

  const Effective e = effective_state(s, opt, w, h);
  const LightingSetup lighting = prepare_lighting(s);
  const FogSetup fog = prepare_fog(s);
  const std::vector<SetupTriangle> tris = geometry(s, m, e, lighting, fog, w, h, r.counts);

  FragmentState fs;
  fs.spec = e.spec;
  fs.width = w;
  fs.height = h;
  fs.shading = e.shading;
  fs.depth_test = s.state.depth_test;
  fs.depth_write = s.state.depth_write;
  fs.depth_func = s.state.depth_func;
  fs.depth = e.depth;
  fs.fog = e.fog;
  fs.fog_per_pixel = e.fog_per_pixel;
  fs.fog_setup = fog;
  for (int ch = 0; ch < 3; ++ch)
    fs.fog_rgb8[ch] = static_cast<int>(round_half_up(clamp01(s.fog.color[ch]) * 255.0));
  fs.color565 = e.spec && e.color565;
  fs.dither = e.dither;
  fs.lighting = &lighting;
  // The chip's window z is binary32: good to a Z16 LSB, but only to a few Z24 LSBs near the far
  // plane, so ties are wider there.
  if (e.spec && e.depth == DepthStore::Z16) fs.z_tolerance = 1;
  if (e.spec && e.depth == DepthStore::Z24) fs.z_tolerance = 4;

  fs.track_surface = e.pattern.layers.size() == 1;

  Accumulator acc;
  accumulator_init(acc, w, h);
  LayerBuffers buf;
  if (e.spec) r.edge.assign(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  // RG1_THREADS=1 is the serial definition; the result is the same bit for bit at any count.
  const int threads = worker_threads();
  for (const SampleLayer& layer : e.pattern.layers) {
    // Each band of rows clears and draws its own samples, every triangle in order; then each
    // band of pixels resolves and gathers edges from the finished layer. The counts are
    // integers, summed per band.
    size_layer(layer, fs, buf);
    const Bands sample_rows{layer.ny, kBandRows};
    std::vector<Counts> band_counts(static_cast<size_t>(sample_rows.count()));
    std::vector<RowSpan> spans(tris.size());
    for (size_t k = 0; k < tris.size(); ++k) spans[k] = row_span(tris[k], layer, fs);
    for_each_band(sample_rows, threads, [&](int b, int j0, int j1) {
      clear_rows(fs, s.state.clear_color, s.state.clear_depth, buf, j0, j1);
      Counts& c = band_counts[static_cast<size_t>(b)];
      for (size_t k = 0; k < tris.size(); ++k) {
        if (spans[k].last < j0 || spans[k].first >= j1) continue;
        rasterize(tris[k], layer, fs, buf, c, j0, j1);
      }
    });
    for (const Counts& c : band_counts) {
      r.counts.samples_covered += c.samples_covered;
      r.counts.pixels_drawn += c.pixels_drawn;
    }
    for_each_band(Bands{h, kBandRows}, threads, [&](int, int y0, int y1) {
      accumulate(layer, buf, acc, y0, y1);
      collect_edges(layer, buf, w, r.edge, y0, y1);
    });
    if (e.pattern.layers.size() == 1) {
      r.depth = buf.surface_z;
      r.ambiguous = buf.ambiguous;
    }
  }

  OutputFormat fmt;
  fmt.spec = e.spec;
  // Spec mode: one sample per pixel is already in the buffer format; a supersampled buffer is
  // resolved into the display buffer, written in its format again (docs/arithmetic.md,
  // "Supersampling"). Ideal mode applies a format override once, here.
  const bool resolves = e.spec ? e.aa_resolves : true;
  fmt.color565 = e.color565 && resolves;
  fmt.dither = e.dither;
  resolve_output(acc, e.pattern.weight_den, fmt, r.image, opt.want_linear_rgb ? &r.linear_rgb : nullptr);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace rg1::golden
