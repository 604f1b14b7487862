#include "sim/cli/commands.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "sim/compare/png_io.h"
#include "sim/compare/report_json.h"
#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/render/render.h"
#include "sim/scene/loader.h"

namespace rg1::cli {

namespace {

std::string frame_path(const std::string& out, int f) {
  const auto dot = out.rfind('.');
  const std::string stem = dot == std::string::npos ? out : out.substr(0, dot);
  char buf[16];
  std::snprintf(buf, sizeof buf, "_%04d", f);
  return stem + buf + ".png";
}

scene::Shading parse_shading(const std::string& s) {
  if (s == "flat") return scene::Shading::Flat;
  if (s == "gouraud") return scene::Shading::Gouraud;
  if (s == "phong") return scene::Shading::Phong;
  throw std::invalid_argument("unknown shading '" + s + "' (flat, gouraud, phong)");
}

scene::AAMode parse_aa(const std::string& s) {
  if (s == "none") return scene::AAMode::None;
  if (s == "grid2x2") return scene::AAMode::Grid2x2;
  if (s == "grid4x4") return scene::AAMode::Grid4x4;
  if (s == "rotated4") return scene::AAMode::Rotated4;
  if (s == "random") return scene::AAMode::Random;
  if (s == "quincunx") return scene::AAMode::Quincunx;
  throw std::invalid_argument("unknown AA mode '" + s + "' (none, grid2x2, grid4x4, rotated4, random, quincunx)");
}

void write_json(const std::string& path, const nlohmann::json& j) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << j.dump(2) << "\n";
  if (!f) throw std::runtime_error("cannot write " + path);
}

uint64_t counter(const render::RenderResult& r, const char* name) {
  const auto it = r.counters.find(name);
  return it == r.counters.end() ? 0 : it->second;
}

}  // namespace

int render_command(const RenderArgs& a, std::ostream& out) {
  const scene::Scene s = scene::load_scene(a.scene);
  render::RenderOptions opt;
  opt.fidelity = render::parse_fidelity(a.fidelity);
  if (a.memory_mib < 1 || a.memory_mib > 16) throw std::invalid_argument("--memory-mib must be 1..16 (the aperture is 16 MiB)");
  opt.memory_bytes = static_cast<uint32_t>(a.memory_mib) << 20;
  const render::RenderResult r = render::render_scene(s, opt);

  if (a.out) {
    if (a.all_frames) {
      for (size_t f = 0; f < r.frames.size(); ++f) write_png(frame_path(*a.out, static_cast<int>(f)), r.frames[f]);
    } else {
      write_png(*a.out, r.frames.back());
    }
  }

  nlohmann::json rep;
  rep["scene"] = a.scene;
  rep["fidelity"] = render::fidelity_name(opt.fidelity);
  rep["width"] = s.viewport.width;
  rep["height"] = s.viewport.height;
  rep["frames"] = r.frames.size();
  rep["wall_seconds"] = r.wall_seconds;
  rep["counters"] = r.counters;
  rep["driver"] = {{"writes", r.driver.writes}, {"writes_skipped", r.driver.writes_skipped},
                   {"reads", r.driver.reads}, {"fifo_polls", r.driver.fifo_polls}};
  rep["bus_errors"] = r.bus_errors;
  rep["memory_used_bytes"] = r.memory_used;
  rep["cycles"] = nullptr;  // the functional fidelity has no time

  out << "rg1 render " << a.scene << " (" << render::fidelity_name(opt.fidelity) << ", " << s.viewport.width << "x"
      << s.viewport.height << ", " << r.frames.size() << " frame" << (r.frames.size() == 1 ? "" : "s") << ")\n";
  if (a.out) out << "  image      " << *a.out << "\n";

  bool ok = true;
  if (!a.no_golden) {
    nlohmann::json frames = nlohmann::json::array();
    double golden_wall = 0;
    render::Accuracy worst;
    bool have_worst = false;
    for (size_t f = 0; f < r.frames.size(); ++f) {
      const golden::Result g = golden::render(s, golden::Options{}, static_cast<int>(f));
      golden_wall += g.wall_seconds;
      const render::Accuracy acc = render::judge(r.frames[f], g.image, g.counts.pixels_drawn);
      nlohmann::json jf = to_json(acc.cmp);
      jf["within_bound"] = acc.within_bound;
      jf["golden_pixels_drawn"] = acc.reference_pixels;
      frames.push_back(jf);
      if (!have_worst || acc.cmp.max_abs_error > worst.cmp.max_abs_error || !acc.within_bound) {
        worst = acc;
        have_worst = true;
      }
      if (a.diff && f + 1 == r.frames.size()) write_png(*a.diff, diff_heat_map(r.frames[f], g.image));
    }
    ok = worst.within_bound;
    nlohmann::json err = to_json(worst.cmp);
    err["golden_mode"] = "spec";
    err["within_bound"] = worst.within_bound;
    err["verdict"] = worst.verdict;
    err["per_frame"] = frames;
    rep["error"] = err;
    rep["golden_wall_seconds"] = golden_wall;
    char line[512];
    std::snprintf(line, sizeof line,
                  "  vs golden  PSNR %.2f dB, max abs error %d LSB, mean %.4f LSB, SSIM %.5f, %d pixels differ "
                  "(%d on edges, %d inside)\n             %s\n",
                  worst.cmp.psnr_db, worst.cmp.max_abs_error, worst.cmp.mean_abs_error, worst.cmp.ssim,
                  worst.cmp.differing_pixels, worst.cmp.edges.differing_pixels, worst.cmp.interiors.differing_pixels,
                  worst.verdict.c_str());
    out << line;
    std::snprintf(line, sizeof line, "  golden     %.3f s wall\n", golden_wall);
    out << line;
  }
  char line[512];
  std::snprintf(line, sizeof line,
                "  work       %llu indices (%llu shaded, %llu vertex-cache hits); %llu triangles: %llu back-facing, "
                "%llu zero-area, %llu off-screen, %llu clip-rejected, %llu clipped, %llu non-finite, %llu drawn\n"
                "             %llu samples rasterized, %llu Z-failed, %llu written; %llu spans\n",
                (unsigned long long)counter(r, "vertices_in"), (unsigned long long)counter(r, "vertices_shaded"),
                (unsigned long long)counter(r, "vertex_cache_hits"), (unsigned long long)counter(r, "triangles_in"),
                (unsigned long long)counter(r, "tri_culled_back"), (unsigned long long)counter(r, "tri_culled_zero_area"),
                (unsigned long long)counter(r, "tri_culled_offscreen"), (unsigned long long)counter(r, "tri_clip_rejected"),
                (unsigned long long)counter(r, "tri_clipped"), (unsigned long long)counter(r, "tri_nonfinite"),
                (unsigned long long)counter(r, "tri_rasterized"), (unsigned long long)counter(r, "samples_rasterized"),
                (unsigned long long)counter(r, "z_failed"), (unsigned long long)counter(r, "samples_written"),
                (unsigned long long)counter(r, "spans"));
  out << line;
  std::snprintf(line, sizeof line, "  driver     %llu MMIO writes, %llu state writes skipped (unchanged), %llu reads\n",
                (unsigned long long)r.driver.writes, (unsigned long long)r.driver.writes_skipped,
                (unsigned long long)r.driver.reads);
  out << line;
  out << "  cycles     n/a (the functional fidelity has no time; use --fidelity approx)\n";
  std::snprintf(line, sizeof line, "  wall       %.4f s (driver + chip, %s)\n", r.wall_seconds, render::fidelity_name(opt.fidelity));
  out << line;

  if (a.report) write_json(*a.report, rep);
  return (a.check && !ok) ? 2 : 0;
}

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
  if (a.shading) o.shading = parse_shading(*a.shading);
  if (a.aa) o.aa = parse_aa(*a.aa);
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

}  // namespace rg1::cli
