#include "sim/cli/commands.h"
#include "sim/cli/subcommand.h"
#include <iostream>
#include <memory>

#include <malloc.h>

#include <chrono>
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
#include "sim/render/scene_player.h"
#include "sim/render/timing_report.h"
#include "sim/report/html_report.h"
#include "sim/input/limits.h"
#include "sim/scene/loader.h"

namespace rg1::cli {

namespace {

// The HTML report's timeline: at most this many intervals (a few hundred points per series keep
// the page small and still show every frame of a short run), and these registry tracks.
constexpr size_t kHtmlTimelineSamples = 400;
std::vector<std::string> html_timeline_tracks() {
  std::vector<std::string> v;
  for (int u = 0; u < sc::kUnitCount; ++u) v.push_back(sc::unit_name(u));
  v.insert(v.end(), {"memory", "bandwidth"});
  return v;
}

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

// Each frame allocates and frees tens of MB (the frame read back, the golden model's sample
// layers and accumulator, the comparison's planes). Above glibc's mmap threshold, or once the
// heap top is trimmed, freed memory goes back to the kernel and every page faults in again on
// the next frame: on the development VM those faults were most of the golden model's and the
// comparison's time. Freed memory stays in the heap instead (the peak is one frame's worth, so
// memory stays flat over frames); allocations above 32 MiB, glibc's limit for the threshold,
// still map their own pages.
static void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

int render_command(const RenderArgs& a, std::ostream& out) {
  keep_freed_memory();
  const scene::Scene s = scene::load_scene(a.scene);
  render::RenderOptions opt = chip_options(a.chip);
  opt.fidelity = render::parse_fidelity(a.fidelity);
  if (a.rtl) {
    if (opt.fidelity != render::Fidelity::Rtl) throw std::invalid_argument("--rtl needs --fidelity rtl");
    opt.rtl_units = render::parse_rtl_units(*a.rtl);
  }
  if (a.capture) opt.capture_path = *a.capture;
  opt.validate = a.validate;
  opt.swap_interval = a.swap_interval;
  opt.timing.trace_interval_cycles = a.trace_interval;
  if ((a.trace || a.trace_csv || a.html) && a.trace_interval == 0)
    throw std::invalid_argument("--trace-interval must be at least 1 cycle");
  // The page's timeline: at most this many intervals, whatever the run's length.
  if (a.html) opt.keep_samples = kHtmlTimelineSamples;
  if (a.trace || a.trace_csv) {
    if (opt.fidelity == render::Fidelity::Functional)
      throw std::invalid_argument("--trace and --trace-csv need a timed fidelity (--fidelity approx): functional has no time");
    if (a.trace) opt.trace_path = *a.trace;
    if (a.trace_csv) opt.csv_path = *a.trace_csv;
    opt.trace_select = a.trace_select;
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
  // Every per-frame job runs as the frame is shown, so only the last frame is held and memory
  // stays flat however many frames the scene has (docs/robustness.md).
  opt.keep_frames = false;
  // Flip records, per-frame snapshots and regions are listed only by --report and --stats.
  opt.keep_history = a.report || a.stats || a.html;  // they list every frame and region
  nlohmann::json per_frame = nlohmann::json::array();
  double golden_wall = 0, compare_wall = 0;  // the golden model's and the judge's, over all frames
  render::Accuracy worst;
  bool have_worst = false;
  const bool full_report = a.report || a.html;  // per-frame entries, only when a report asks for them
  Image last_golden;  // for --diff and --html, of the last frame
  const bool frame_sink = (a.out && a.all_frames) || !a.no_golden;
  // Without a per-frame job no frame is read until the run is over (only the last is written).
  if (frame_sink) opt.on_frame = [&](int f, const Image& img) {
    if (a.out && a.all_frames) write_png(frame_path(*a.out, f), img);
    if (a.no_golden) return;
    golden::Result g = golden::render(s, golden::Options{}, f);
    golden_wall += g.wall_seconds;
    const auto c0 = std::chrono::steady_clock::now();
    const render::Accuracy acc = render::judge(img, g, s.state.color_format == scene::ColorFormat::RGB565);
    compare_wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    if (full_report) {  // one entry a frame
      nlohmann::json jf = to_json(acc.cmp);
      jf["within_bound"] = acc.within_bound;
      jf["golden_pixels_drawn"] = acc.reference_pixels;
      jf["masked_depth_ties"] = acc.masked_pixels;
      jf["edge_pixels_left_out"] = acc.edge_pixels;
      per_frame.push_back(jf);
    }
    if (!have_worst || acc.cmp.max_abs_error > worst.cmp.max_abs_error || !acc.within_bound) {
      worst = acc;
      have_worst = true;
    }
    if (a.diff || a.html) last_golden = std::move(g.image);
  };
  const render::RenderResult r = render::render_scene(s, opt);

  if (a.out && !a.all_frames) write_png(*a.out, r.frames.back());

  nlohmann::json rep;
  rep["scene"] = a.scene;
  add_provenance(rep, "scene", a.scene, opt);
  rep["fidelity"] = render::fidelity_name(opt.fidelity);
  rep["width"] = s.viewport.width;
  rep["height"] = s.viewport.height;
  rep["frames"] = r.frame_count;
  rep["wall_seconds"] = r.wall_seconds;
  rep["counters"] = r.counters;
  rep["driver"] = {{"writes", r.driver.writes}, {"state_writes", r.driver.state_writes}, {"writes_skipped", r.driver.writes_skipped},
                   {"reads", r.driver.reads}, {"fifo_polls", r.driver.fifo_polls}};
  rep["bus_errors"] = r.bus_errors;
  rep["memory_used_bytes"] = r.memory_used;
  if (r.timing) {
    if (full_report) render::add_timing_json(rep, *r.timing);  // an entry per flip: only for a report
    if (r.approx_reference) rep["rtl_vs_approx"] = render::to_json(render::compare_rtl(r));
  } else {
    rep["cycles"] = nullptr;  // the functional fidelity has no time
    rep["total_cycles"] = nullptr;
  }

  out << "rg1 render " << a.scene << " (" << render::fidelity_name(opt.fidelity) << ", " << s.viewport.width << "x"
      << s.viewport.height << ", " << r.frame_count << " frame" << (r.frame_count == 1 ? "" : "s") << ")\n";
  if (a.out) out << "  image      " << *a.out << "\n";

  bool ok = true;
  if (!a.no_golden) {
    if (a.diff) write_png(*a.diff, diff_heat_map(r.frames.back(), last_golden));
    ok = worst.within_bound;
    nlohmann::json err = to_json(worst.cmp);
    err["golden_mode"] = "spec";
    err["within_bound"] = worst.within_bound;
    err["verdict"] = worst.verdict;
    err["per_frame"] = per_frame;
    rep["error"] = err;
    rep["golden_wall_seconds"] = golden_wall;
    rep["compare_wall_seconds"] = compare_wall;
    char line[512];
    std::snprintf(line, sizeof line,
                  "  vs golden  PSNR %.2f dB, max abs error %d LSB, mean %.4f LSB, SSIM %.5f, %d pixels differ "
                  "(%d on edges, %d inside)\n             %s\n",
                  worst.cmp.psnr_db, worst.cmp.max_abs_error, worst.cmp.mean_abs_error, worst.cmp.ssim,
                  worst.cmp.differing_pixels, worst.cmp.edges.differing_pixels, worst.cmp.interiors.differing_pixels,
                  worst.verdict.c_str());
    out << line;
    std::snprintf(line, sizeof line, "  golden     %.3f s wall; comparison %.3f s wall\n", golden_wall, compare_wall);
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
  std::snprintf(line, sizeof line, "  driver     %llu MMIO writes, %llu state writes, %llu skipped (unchanged), %llu reads\n",
                (unsigned long long)r.driver.writes, (unsigned long long)r.driver.state_writes,
                (unsigned long long)r.driver.writes_skipped,
                (unsigned long long)r.driver.reads);
  out << line;
  if (r.timing) {
    render::print_timing(out, *r.timing);
    if (r.approx_reference) render::print_rtl_comparison(out, render::compare_rtl(r));
  } else {
    out << "  cycles     n/a (the functional fidelity has no time; use --fidelity approx)\n";
  }
  if (r.timing) {
    // Start-up is the kernel context, the modules and the chip's video memory; the run is the
    // simulation, whose time the real-time factor divides by.
    std::snprintf(line, sizeof line, "  wall       %.4f s (driver + chip, %s): start-up %.4f s, run %.4f s (cpu %.4f s)\n",
                  r.wall_seconds, render::fidelity_name(opt.fidelity), r.wall_seconds - r.timing->wall_seconds,
                  r.timing->wall_seconds, r.timing->cpu_seconds);
  } else {
    std::snprintf(line, sizeof line, "  wall       %.4f s (driver + chip, %s)\n", r.wall_seconds, render::fidelity_name(opt.fidelity));
  }
  out << line;

  if (a.report) write_json(*a.report, rep);
  if (a.html) {
    std::vector<report::PageImage> images = {{"chip", r.frames.back()}};
    if (!a.no_golden) {
      images.push_back({"golden (spec mode)", last_golden});
      images.push_back({"difference (heat map)", diff_heat_map(r.frames.back(), last_golden)});
    }
    const traces::Timeline timeline = r.timing ? traces::timeline_of(r.timing->samples, html_timeline_tracks()) : traces::Timeline{};
    report::write_page(*a.html, report::render_page(rep, images, timeline, kHtmlTimelineSamples));
  }
  if (a.stats) {
    if (!r.timing) throw std::invalid_argument("--stats needs a timed fidelity (--fidelity approx): functional has no time");
    std::ofstream f(*a.stats);
    f << render::stats_text(*r.timing);
    if (!f) throw std::runtime_error("cannot write " + *a.stats);
  }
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
  r->add_flag("--validate", a->validate, "Check every bus access against rg1_regs.json; stop at the first violation (docs/driver.md)");
  r->add_option("--report", a->report, "JSON report file");
  r->add_option("--diff", a->diff, "Heat map of chip vs golden (PNG)");
  r->add_flag("--no-golden", a->no_golden, "Skip the golden model and the comparison");
  r->add_flag("--check", a->check, "Exit with 2 when the image breaks the error bound of docs/arithmetic.md");
  r->add_option("--capture", a->capture, "Record every host access into a .rg1cap file (rg1 replay, rg1 dump)");
  r->add_option("--trace", a->trace, "approx: write a Chrome/Perfetto JSON trace of the counters (docs/timing.md)");
  r->add_option("--trace-csv", a->trace_csv, "approx: write the counter samples as CSV, one row per sample, cumulative counters");
  r->add_option("--trace-select", a->trace_select,
                "approx: keep only the counter tracks / CSV columns starting with these (comma-separated: tnl,memory,bandwidth)");
  r->add_option("--html", a->html,
                "One self-contained HTML page: images, timeline, frame and draw tables (docs/analysis.md)");
  r->add_option("--stats", a->stats, "approx: per-frame and per-draw statistics as text (gem5 stats.txt style)");
  r->add_option("--wave", a->wave,
                "rtl: FST of each RTL unit's signals for GTKWave, FILE.fst -> FILE.UNIT.fst (docs/rtl.md)");
  r->add_option("--vcd", a->vcd, "approx, rtl: VCD of unit states, FIFO levels, memory busy (FILE.vcd, docs/timing.md)");
  r->add_option("--trace-interval", a->trace_interval, "approx: cycles between trace counter samples")->default_val(1000);
  r->add_option("--swap-interval", a->swap_interval, "Override the scene's swap interval (0: flip at once, for benchmarks)");
  add_chip_options(r, std::shared_ptr<ChipArgs>(a, &a->chip));
  return {r, [a] { return render_command(*a, std::cout); }};
}

}  // namespace rg1::cli
