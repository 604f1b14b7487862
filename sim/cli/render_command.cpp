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
#include "sim/render/accuracy.h"
#include "sim/render/render.h"
#include "sim/render/rtl_units.h"
#include "sim/render/timing_report.h"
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
  if (a.rtl) {
    if (opt.fidelity != render::Fidelity::Rtl) throw std::invalid_argument("--rtl needs --fidelity rtl");
    opt.rtl_units = render::parse_rtl_units(*a.rtl);
  }
  if (a.memory_mib < 1 || a.memory_mib > 16) throw std::invalid_argument("--memory-mib must be 1..16 (the aperture is 16 MiB)");
  opt.memory_bytes = static_cast<uint32_t>(a.memory_mib) << 20;
  if (a.capture) opt.capture_path = *a.capture;
  opt.swap_interval = a.swap_interval;
  if (!(a.clock_mhz >= 1.0 && a.clock_mhz <= 1000.0)) throw std::invalid_argument("--clock-mhz must be 1..1000");
  if (a.pipes != 1 && a.pipes != 2 && a.pipes != 4) throw std::invalid_argument("--pipes must be 1, 2 or 4");
  opt.timing.core_clock_hz = a.clock_mhz * 1e6;
  opt.timing.pixel_pipes = static_cast<uint32_t>(a.pipes);
  if (a.batch_triangles < 1 || a.batch_triangles > 4096) throw std::invalid_argument("--batch-triangles must be 1..4096");
  opt.timing.batch_triangles = static_cast<uint32_t>(a.batch_triangles);
  opt.timing.trace_interval_cycles = a.trace_interval;
  if (a.trace || a.trace_csv) {
    if (opt.fidelity == render::Fidelity::Functional)
      throw std::invalid_argument("--trace and --trace-csv need a timed fidelity (--fidelity approx): functional has no time");
    if (a.trace_interval == 0) throw std::invalid_argument("--trace-interval must be at least 1 cycle");
    if (a.trace) opt.trace_path = *a.trace;
    if (a.trace_csv) opt.csv_path = *a.trace_csv;
  }
  if (a.wave) {
    if (opt.fidelity != render::Fidelity::Rtl)
      throw std::invalid_argument("--wave records the verilated units' signals and needs --fidelity rtl");
    opt.wave_path = *a.wave;
  }
  if (a.vcd) {
    if (opt.fidelity == render::Fidelity::Functional)
      throw std::invalid_argument("--vcd needs a timed fidelity (--fidelity approx or rtl): functional has no time");
    opt.vcd_path = *a.vcd;
  }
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
  if (r.timing) {
    render::add_timing_json(rep, *r.timing);
    if (r.approx_reference) rep["rtl_vs_approx"] = render::to_json(render::compare_rtl(r));
  } else {
    rep["cycles"] = nullptr;  // the functional fidelity has no time
    rep["total_cycles"] = nullptr;
  }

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
      const render::Accuracy acc = render::judge(r.frames[f], g.image, g.counts.pixels_drawn, s.state.color_format == scene::ColorFormat::RGB565, g.ambiguous);
      nlohmann::json jf = to_json(acc.cmp);
      jf["within_bound"] = acc.within_bound;
      jf["golden_pixels_drawn"] = acc.reference_pixels;
      jf["masked_depth_ties"] = acc.masked_pixels;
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
  if (r.timing) {
    render::print_timing(out, *r.timing);
    if (r.approx_reference) render::print_rtl_comparison(out, render::compare_rtl(r));
  } else {
    out << "  cycles     n/a (the functional fidelity has no time; use --fidelity approx)\n";
  }
  std::snprintf(line, sizeof line, "  wall       %.4f s (driver + chip, %s)\n", r.wall_seconds, render::fidelity_name(opt.fidelity));
  out << line;

  if (a.report) write_json(*a.report, rep);
  return (a.check && !ok) ? 2 : 0;
}


Subcommand add_render(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* r = app.add_subcommand("render", "Render a scene through the driver and the chip, compare with the golden model");
  r->add_option("scene", a->scene, "Scene file (JSON)")->required();
  r->add_option("--fidelity", a->fidelity, "functional | approx | rtl")->default_val("approx");
  r->add_option("--rtl", a->rtl,
                "rtl: the RTL units to run inside approx, comma-separated (" + render::rtl_unit_names() +
                    "; default: all)");
  r->add_option("--out", a->out, "PNG of the last frame (frame-numbered files with --all-frames)");
  r->add_flag("--all-frames", a->all_frames, "Write every frame: OUT becomes NAME_0000.png, ...");
  r->add_option("--report", a->report, "JSON report file");
  r->add_option("--diff", a->diff, "Heat map of chip vs golden (PNG)");
  r->add_flag("--no-golden", a->no_golden, "Skip the golden model and the comparison");
  r->add_flag("--check", a->check, "Exit with 2 when the image breaks the error bound of docs/arithmetic.md");
  r->add_option("--memory-mib", a->memory_mib, "Video memory of the board")->default_val(4);
  r->add_option("--capture", a->capture, "Record every host access into a .rg1cap file (rg1 replay, rg1 dump)");
  r->add_option("--trace", a->trace, "approx: write a Chrome/Perfetto JSON trace of the counters (docs/timing.md)");
  r->add_option("--trace-csv", a->trace_csv, "approx: write the counter samples as CSV, one row per sample, cumulative counters");
  r->add_option("--wave", a->wave,
                "rtl: FST of each RTL unit's signals for GTKWave, FILE.fst -> FILE.UNIT.fst (docs/rtl.md)");
  r->add_option("--vcd", a->vcd, "approx, rtl: VCD of unit states, FIFO levels, memory busy (FILE.vcd, docs/timing.md)");
  r->add_option("--trace-interval", a->trace_interval, "approx: cycles between trace counter samples")->default_val(1000);
  r->add_option("--swap-interval", a->swap_interval, "Override the scene's swap interval (0: flip at once, for benchmarks)");
  r->add_option("--clock-mhz", a->clock_mhz, "approx: core clock")->default_val(100.0);
  r->add_option("--pipes", a->pipes, "approx: pixel pipes (1, 2, 4)")->default_val(1);
  r->add_option("--batch-triangles", a->batch_triangles,
                "approx: triangles per unit of work between pipeline units (1: finest timing, slowest)")
      ->default_val(8);
  return {r, [a] { return render_command(*a, std::cout); }};
}

}  // namespace rg1::cli
