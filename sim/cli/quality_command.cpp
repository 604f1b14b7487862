// rg1 quality: the error-against-run-time table of one scene (sim/render/quality.h).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/cli/subcommand.h"
#include "sim/compare/report_json.h"
#include "sim/render/quality.h"
#include "sim/report/html_report.h"
#include "sim/cli/chip_options.h"
#include "sim/scene/loader.h"

namespace rg1::cli {

namespace {

struct QualityArgs {
  std::string scene;
  std::optional<std::string> report, html;
  int samples_per_axis = 8;
  bool no_chip = false;
  ChipArgs chip;
};

std::string psnr(double db) {
  if (std::isinf(db)) return "   inf";
  char b[16];
  std::snprintf(b, sizeof b, "%6.2f", db);
  return b;
}

void print_row(const render::QualityRow& r) {
  char line[256];
  std::snprintf(line, sizeof line, "%-22s %s %7.3f %7.4f %8.3f", r.name.c_str(), psnr(r.golden_vs_ideal.psnr_db).c_str(),
                r.golden_vs_ideal.mean_abs_error, r.golden_vs_ideal.ssim, r.golden_wall_seconds);
  std::cout << line;
  if (r.chip_vs_ideal) {
    std::snprintf(line, sizeof line, "   %s %7.3f %10llu %8.3f %8.3f\n", psnr(r.chip_vs_ideal->psnr_db).c_str(),
                  r.chip_vs_ideal->mean_abs_error, static_cast<unsigned long long>(r.chip_cycles), r.chip_frame_ms,
                  r.chip_wall_seconds);
    std::cout << line;
  } else {
    std::cout << "   chip: " << r.chip_missing << "\n";
  }
}

int run_quality(const QualityArgs& a) {
  const scene::Scene s = scene::load_scene(a.scene);
  render::QualityOptions o;
  o.ideal_samples_per_axis = a.samples_per_axis;
  o.run_chip = !a.no_chip;
  o.chip = chip_options(a.chip, o.chip);
  std::cout << "rg1 quality " << a.scene << ": error against the ideal (golden: per-pixel Phong, exact depth, "
            << a.samples_per_axis << "x" << a.samples_per_axis << " samples per pixel)\n"
            << "                       ---- golden spec mode vs ideal -----   ----------- chip (approx) vs ideal, swap interval 0 -----------\n"
            << "configuration            PSNR    mean    SSIM   wall s     PSNR    mean     cycles frame ms   wall s\n";
  o.on_row = print_row;
  const render::QualityTable t = render::quality_table(s, o);
  std::printf("ideal reference: %.3f s wall\n", t.ideal_wall_seconds);
  if (a.report || a.html) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : t.rows) {
      nlohmann::json j = {{"name", r.name}, {"golden_vs_ideal", to_json(r.golden_vs_ideal)},
                          {"golden_wall_seconds", r.golden_wall_seconds}, {"chip_has_it", r.chip_has_it}};
      if (r.chip_vs_ideal) {
        j["chip_vs_ideal"] = to_json(*r.chip_vs_ideal);
        j["chip_cycles"] = r.chip_cycles;
        j["chip_frame_ms"] = r.chip_frame_ms;
        j["chip_wall_seconds"] = r.chip_wall_seconds;
      } else {
        j["chip_missing"] = r.chip_missing;
      }
      rows.push_back(j);
    }
    nlohmann::json rep = {{"scene", a.scene}, {"ideal_samples_per_axis", t.ideal_samples_per_axis},
                          {"ideal_wall_seconds", t.ideal_wall_seconds}, {"rows", rows}};
    add_provenance(rep, "scene", a.scene, o.chip);
    if (a.report) {
      std::ofstream f(*a.report);
      f << rep.dump(2) << "\n";
      if (!f) throw std::runtime_error("cannot write " + *a.report);
    }
    if (a.html) report::write_page(*a.html, report::quality_page(rep));
  }
  return 0;
}

}  // namespace

Subcommand add_quality(CLI::App& app) {
  auto a = std::make_shared<QualityArgs>();
  CLI::App* c = app.add_subcommand("quality", "Error against the ideal image beside run time, across shading, AA, depth, colour and fog configurations");
  c->add_option("scene", a->scene, "Scene file (JSON)")->required();
  c->add_option("--report", a->report, "JSON report file");
  c->add_option("--html", a->html, "One self-contained HTML page: the table and the error-against-frame-time chart");
  c->add_option("--samples-per-axis", a->samples_per_axis, "Samples per pixel axis of the ideal reference")->default_val(8);
  c->add_flag("--no-chip", a->no_chip, "Golden model only (no chip runs)");
  add_chip_options(c, std::shared_ptr<ChipArgs>(a, &a->chip));
  return {c, [a] { return run_quality(*a); }};
}

}  // namespace rg1::cli
