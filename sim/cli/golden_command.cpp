#include "sim/cli/commands.h"
#include "sim/cli/subcommand.h"
#include <iostream>
#include <memory>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "sim/compare/png_io.h"
#include "sim/compare/report_json.h"
#include "sim/golden/golden.h"
#include "sim/render/sweep.h"
#include "sim/render/accuracy.h"
#include "sim/render/render.h"
#include "sim/scene/loader.h"

namespace rg1::cli {

namespace {

}  // namespace

int golden_command(const GoldenArgs& a, std::ostream& out) {
  const scene::Scene s = scene::load_scene(a.scene);
  golden::Options o;
  if (a.mode == "spec") {
    o.mode = golden::Mode::Spec;
  } else if (a.mode == "ideal") {
    o.mode = golden::Mode::Ideal;
  } else {
    throw std::invalid_argument("unknown golden mode '" + a.mode + "' (spec, ideal)");
  }
  if (a.shading) o.shading = render::parse_shading(*a.shading);
  if (a.aa) o.aa = render::parse_aa_mode(*a.aa);
  o.ideal_samples_per_axis = a.samples_per_axis;
  if (a.frame < 0 || a.frame >= s.frames) throw std::invalid_argument("--frame must be in 0.." + std::to_string(s.frames - 1));
  const golden::Result g = golden::render(s, o, a.frame);
  write_png(a.out, g.image);
  char line[256];
  std::snprintf(line, sizeof line, "rg1 golden %s (%s): %lld pixels drawn, %.3f s wall -> %s\n", a.scene.c_str(),
                a.mode.c_str(), static_cast<long long>(g.counts.pixels_drawn), g.wall_seconds, a.out.c_str());
  out << line;
  return 0;
}


Subcommand add_golden(CLI::App& app) {
  auto a = std::make_shared<GoldenArgs>();
  CLI::App* g = app.add_subcommand("golden", "Render a scene with the golden model alone");
  g->add_option("scene", a->scene, "Scene file (JSON)")->required();
  g->add_option("--out", a->out, "PNG output")->required();
  g->add_option("--mode", a->mode, "spec | ideal")->default_val("spec");
  g->add_option("--shading", a->shading, "flat | gouraud | phong (default: the scene's)");
  g->add_option("--aa", a->aa, "none | grid2x2 | grid4x4 | rotated4 | random | quincunx (default: the scene's)");
  g->add_option("--samples-per-axis", a->samples_per_axis, "Ideal mode's dense pattern")->default_val(8);
  g->add_option("--frame", a->frame, "Frame index")->default_val(0);
  return {g, [a] { return golden_command(*a, std::cout); }};
}

}  // namespace rg1::cli
