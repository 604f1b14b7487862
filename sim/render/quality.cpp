#include "sim/render/quality.h"

#include <stdexcept>

#include "sim/golden/golden.h"
#include "sim/render/render.h"
#include "sim/render/sweep.h"

namespace rg1::render {

namespace {

struct Variant {
  std::string name;
  scene::Shading shading = scene::Shading::Gouraud;
  scene::AAMode aa = scene::AAMode::None;
  scene::DepthFormat depth = scene::DepthFormat::Z16;
  scene::ColorFormat color = scene::ColorFormat::RGBA8888;
  bool dither = true;
  bool fog_per_pixel = false;
};

const char* aa_name(scene::AAMode a) {
  switch (a) {
    case scene::AAMode::None: return "1x";
    case scene::AAMode::Grid2x2: return "grid2x2";
    case scene::AAMode::Grid4x4: return "grid4x4";
    case scene::AAMode::Rotated4: return "rotated4";
    case scene::AAMode::Random: return "random";
    case scene::AAMode::Quincunx: return "quincunx";
  }
  return "?";
}

// The configurations of the table: a baseline, then one axis changed at a time, so each row
// reads as "what this feature buys and costs".
std::vector<Variant> variants(const scene::Scene& s) {
  std::vector<Variant> v;
  const Variant base{"gouraud 1x z16 rgba8888"};
  v.push_back(base);
  Variant x = base;
  x.shading = scene::Shading::Flat;
  x.name = "flat";
  v.push_back(x);
  x = base;
  x.shading = scene::Shading::Phong;
  x.name = "phong (golden only)";
  v.push_back(x);
  for (scene::AAMode a : {scene::AAMode::Quincunx, scene::AAMode::Grid2x2, scene::AAMode::Rotated4,
                          scene::AAMode::Random, scene::AAMode::Grid4x4}) {
    x = base;
    x.aa = a;
    x.name = std::string("aa ") + aa_name(a);
    v.push_back(x);
  }
  x = base;
  x.depth = scene::DepthFormat::Z24;
  x.name = "z24";
  v.push_back(x);
  x.depth = scene::DepthFormat::Z32F;
  x.name = "z32f";
  v.push_back(x);
  x = base;
  x.color = scene::ColorFormat::RGB565;
  x.name = "rgb565 dithered";
  v.push_back(x);
  x.dither = false;
  x.name = "rgb565 plain";
  v.push_back(x);
  if (s.fog.mode != scene::FogMode::Off) {
    x = base;
    x.fog_per_pixel = true;
    x.name = "fog per pixel";
    v.push_back(x);
  }
  return v;
}

scene::Scene apply(const scene::Scene& s, const Variant& v) {
  scene::Scene o = s;
  o.frames = 1;
  o.state.shading = v.shading;
  o.state.aa = v.aa;
  o.state.depth_format = v.depth;
  o.state.color_format = v.color;
  o.state.dither = v.dither;
  o.fog.per_pixel = v.fog_per_pixel;
  o.state.swap_interval = 0;
  ensure_jitter(o);
  return o;
}

}  // namespace

QualityTable quality_table(const scene::Scene& s, const QualityOptions& qo) {
  QualityTable t;
  t.scene = s.path;
  t.ideal_samples_per_axis = qo.ideal_samples_per_axis;
  golden::Options ideal;
  ideal.mode = golden::Mode::Ideal;
  ideal.shading = scene::Shading::Phong;
  ideal.ideal_samples_per_axis = qo.ideal_samples_per_axis;
  scene::Scene base = s;
  base.frames = 1;
  const golden::Result ref = golden::render(base, ideal);
  t.ideal_wall_seconds = ref.wall_seconds;

  for (const Variant& v : variants(s)) {
    const scene::Scene vs = apply(s, v);
    QualityRow row;
    row.name = v.name;
    const golden::Result g = golden::render(vs, golden::Options{});
    row.golden_wall_seconds = g.wall_seconds;
    row.golden_vs_ideal = compare(ref.image, g.image);
    if (v.shading == scene::Shading::Phong) {
      row.chip_missing = "the chip shades per vertex";
    } else if (v.depth == scene::DepthFormat::Z32F) {
      row.chip_missing = "the chip has no Z32F unit";
    } else if (qo.run_chip) {
      RenderOptions ro = qo.chip;
      ro.fidelity = Fidelity::Approx;
      ro.swap_interval = 0;
      ro.keep_frames = false;  // the last frame and the totals are all a row needs
      ro.keep_history = false;
      try {
        const RenderResult r = render_scene(vs, ro);
        row.chip_has_it = true;
        row.chip_vs_ideal = compare(ref.image, r.frames.back());
        row.chip_wall_seconds = r.wall_seconds;
        if (r.timing) {
          row.chip_cycles = r.timing->total_cycles;
          row.chip_frame_ms = r.timing->chip_seconds * 1e3;
        }
      } catch (const std::exception& e) {
        row.chip_missing = e.what();  // e.g. the buffers do not fit the board
      }
    } else {
      row.chip_missing = "not run (--no-chip)";
    }
    if (qo.on_row) qo.on_row(row);
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace rg1::render
