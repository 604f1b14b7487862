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
          any |= buf.edge[static_cast<size_t>(j - buf.j_base) * static_cast<size_t>(buf.nx) + static_cast<size_t>(i)];
      if (any) edge[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)] = 1;
    }
  }
}

// Rows per band: small enough that two threads balance over a frame whose drawing sits in a
// few rows and that a band's buffers (every sample layer in turn) stay in the core's cache,
// large enough that a triangle is drawn in few bands.
constexpr int kBandRows = 8;

// The triangles each band of rows draws, in submission order: those whose rows in some layer
// (`spans`, [layer][triangle]) meet the band's rows widened by `reach` below.
std::vector<std::vector<uint32_t>> bin_triangles(const std::vector<std::vector<RowSpan>>& spans, size_t count,
                                                 const Bands& bands, int reach) {
  std::vector<std::vector<uint32_t>> bins(static_cast<size_t>(bands.count()));
  for (size_t k = 0; k < count; ++k) {
    int first = std::numeric_limits<int>::max(), last = -1;
    for (const std::vector<RowSpan>& layer : spans) {
      if (layer[k].first > layer[k].last) continue;
      first = std::min(first, layer[k].first);
      last = std::max(last, layer[k].last);
    }
    if (last < 0) continue;
    // Band b reads rows [begin(b), end(b) + reach).
    const int b0 = std::max(0, (first - reach) / bands.grain), b1 = std::min(bands.count() - 1, last / bands.grain);
    for (int b = b0; b <= b1; ++b) bins[static_cast<size_t>(b)].push_back(static_cast<uint32_t>(k));
  }
  return bins;
}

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
  if (e.spec) r.edge.assign(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  const std::vector<SampleLayer>& layers = e.pattern.layers;
  const bool one_layer = layers.size() == 1;
  if (one_layer) {
    r.depth.assign(static_cast<size_t>(w) * static_cast<size_t>(h), std::numeric_limits<double>::quiet_NaN());
    r.ambiguous.assign(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  }
  // Every layer has the viewport's cells; a quincunx corner pixel also reads the row below.
  int reach = 0;
  for (const SampleLayer& layer : layers) reach = std::max(reach, layer.corner_splat ? 1 : 0);
  // Band by band, every layer in turn: a band clears and draws its rows of a layer (plus the
  // `reach` rows below that its pixels read), every triangle in order, then adds them to its
  // pixels. A sample depends only on the triangles and its own cell, and a pixel adds its
  // layers in layer order, so the result is that of layer after layer over the whole frame, at
  // any thread count (RG1_THREADS=1 is the serial definition). The triangles are set up, clipped
  // and binned to the bands once; a band's buffers stay in cache across its layers. Rows below
  // the band are drawn again by the next band, counted there only.
  const Bands bands{h, kBandRows};
  std::vector<std::vector<RowSpan>> spans(layers.size(), std::vector<RowSpan>(tris.size()));
  for (size_t l = 0; l < layers.size(); ++l)
    for (size_t k = 0; k < tris.size(); ++k) spans[l][k] = row_span(tris[k], layers[l], fs);
  const std::vector<std::vector<uint32_t>> bins = bin_triangles(spans, tris.size(), bands, reach);
  std::vector<Counts> band_counts(static_cast<size_t>(bands.count()));
  for_each_band(bands, worker_threads(), [&](int b, int y0, int y1) {
    const int j1 = std::min(h, y1 + reach);
    LayerBuffers buf;
    // On the stack, not in band_counts: neighbouring bands run at once on other cores, and a
    // count bumped at every sample in a shared cache line costs more than the drawing.
    Counts c;
    Counts below;  // the rows under the band: the next band's to count
    for (size_t l = 0; l < layers.size(); ++l) {
      const SampleLayer& layer = layers[l];
      size_band(layer, fs, y0, j1, buf);
      clear_rows(fs, s.state.clear_color, s.state.clear_depth, buf, y0, j1);
      fill_positions(layer, fs, buf, y0, j1);
      for (const uint32_t k : bins[static_cast<size_t>(b)]) {
        const RowSpan& sp = spans[l][k];
        if (sp.last < y0 || sp.first >= j1) continue;
        rasterize(tris[k], layer, fs, buf, c, y0, y1);
        if (j1 > y1) rasterize(tris[k], layer, fs, buf, below, y1, j1);
      }
      accumulate(layer, buf, acc, y0, y1);
      collect_edges(layer, buf, w, r.edge, y0, y1);
    }
    if (one_layer) {
      const size_t o = static_cast<size_t>(y0) * static_cast<size_t>(w), n = static_cast<size_t>(y1 - y0) * static_cast<size_t>(w);
      std::copy_n(buf.surface_z.begin(), n, r.depth.begin() + static_cast<std::ptrdiff_t>(o));
      std::copy_n(buf.ambiguous.begin(), n, r.ambiguous.begin() + static_cast<std::ptrdiff_t>(o));
    }
    band_counts[static_cast<size_t>(b)] = c;
  });
  for (const Counts& c : band_counts) {
    r.counts.samples_covered += c.samples_covered;
    r.counts.pixels_drawn += c.pixels_drawn;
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
