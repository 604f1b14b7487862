// The sample loops: coverage by the top-left rule, the depth test, the fragment's colour
// (flat, Gouraud or per-sample Phong), fog, and the colour write, for one sample layer.
#pragma once

#include <vector>

#include "sim/golden/depth.h"
#include "sim/golden/fog.h"
#include "sim/golden/golden.h"
#include "sim/golden/lighting.h"
#include "sim/golden/samples.h"
#include "sim/golden/setup.h"

namespace rg1::golden {

// One sample per cell of a layer. Spec mode keeps colours as 8-bit integers (0..255, as read
// back from the buffer format), Ideal mode as doubles in [0, 1].
struct LayerBuffers {
  int nx = 0, ny = 0;  // the layer's cells
  // The buffers hold the layer's rows [j_base, j_base + rows) (a band: size_band()); row j is at
  // offset (j - j_base) * nx. A whole layer (size_layer()) has j_base = 0.
  int j_base = 0;
  std::vector<double> color;      // 3 per sample
  std::vector<double> depth;      // the stored representation (depth.h)
  std::vector<double> surface_z;  // window z of the last fragment written, NaN where none
  // 1 where a fragment met an earlier one within the visibility tolerance (FragmentState::
  // z_tolerance): which of the two wins is decided by rounding, not by the scene.
  std::vector<uint8_t> ambiguous;
  // Spec mode: 1 where the geometry leaves coverage open: a triangle has an edge within the
  // snap error of the sample (its ends moved by one 1/16-pixel step each could move the edge
  // across it) and its fragment would pass the depth test there. `edge_z` is the depth such a
  // fragment would have stored; a later fragment that beats it and is itself certain settles
  // the sample.
  std::vector<uint8_t> edge;
  std::vector<double> edge_z;
  // Ideal mode, stratified layers: each cell's sample position (sample_position()), formed once
  // per layer by fill_positions() instead of once per triangle whose box covers the cell. Empty:
  // rasterize() forms them itself.
  std::vector<glm::dvec2> position;
};

struct FragmentState {
  bool spec = true;
  int width = 0, height = 0;
  scene::Shading shading = scene::Shading::Gouraud;
  bool depth_test = true;
  bool depth_write = true;
  scene::DepthFunc depth_func = scene::DepthFunc::LessEqual;
  DepthStore depth = DepthStore::Z16;
  bool fog = false;
  bool fog_per_pixel = false;
  FogSetup fog_setup;
  int fog_rgb8[3] = {};
  // Spec mode: samples are written in RGB565 (and read back as 8 bits) when set.
  bool color565 = false;
  bool dither = false;
  const LightingSetup* lighting = nullptr;
  // Stored-depth units within which two surfaces count as tied for the visibility check (0:
  // none); spec mode with integer depth only (docs/arithmetic.md, Error bounds).
  double z_tolerance = 0;
  // Keep LayerBuffers::surface_z and ::ambiguous (Result::depth and ::ambiguous read them, for
  // one-sample patterns only); off, the dense reference's 64 layers skip their upkeep.
  bool track_surface = true;
};

// The rows of the layer a triangle's samples can touch (first > last: none).
struct RowSpan {
  int first = 0, last = -1;
};
RowSpan row_span(const SetupTriangle& t, const SampleLayer& layer, const FragmentState& fs);

// Gives the buffers the layer's size; their contents are the clear_rows' to set.
void size_layer(const SampleLayer& layer, const FragmentState& fs, LayerBuffers& buf);
// The same for rows [j0, j1) of the layer only: clear_rows, rasterize and accumulate then take
// rows inside that band.
void size_band(const SampleLayer& layer, const FragmentState& fs, int j0, int j1, LayerBuffers& buf);

// Fills rows [j0, j1) of a sized layer with the clear colour (Spec: rounded to 8 bits and
// converted to the buffer format once, without dither) and the clear depth.
void clear_rows(const FragmentState& fs, const glm::dvec3& clear_color, double clear_depth, LayerBuffers& buf,
                int j0, int j1);

// The sample positions of rows [j0, j1) of a stratified layer into buf.position (ideal mode;
// nothing for other layers, whose positions are two additions).
void fill_positions(const SampleLayer& layer, const FragmentState& fs, LayerBuffers& buf, int j0, int j1);

// size_layer and clear_rows of every row.
void clear_layer(const SampleLayer& layer, const FragmentState& fs, const glm::dvec3& clear_color,
                 double clear_depth, LayerBuffers& buf);

// The triangle's samples in rows [j0, j1) of the layer only: each sample's outcome depends on
// the triangle and what its own cell holds, so rows may be drawn in bands, in any order, and
// on any thread, as long as each band sees the triangles in order.
void rasterize(const SetupTriangle& t, const SampleLayer& layer, const FragmentState& fs,
               LayerBuffers& buf, Counts& counts, int j0, int j1);
// Every row.
void rasterize(const SetupTriangle& t, const SampleLayer& layer, const FragmentState& fs,
               LayerBuffers& buf, Counts& counts);

}  // namespace rg1::golden
