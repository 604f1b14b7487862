// rg1: the command-line tool. Each subcommand is a small function over the libraries; this
// file only parses arguments and prints.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "sim/cli/commands.h"
#include "sim/compare/compare_cli.h"

int main(int argc, char** argv) {
  CLI::App app{"RG-1: a model of a late-1990s fixed-function graphics chip"};
  app.require_subcommand(1);

  rg1::cli::RenderArgs ra;
  CLI::App* render = app.add_subcommand("render", "Render a scene through the driver and the chip, compare with the golden model");
  render->add_option("scene", ra.scene, "Scene file (JSON)")->required();
  render->add_option("--fidelity", ra.fidelity, "functional | approx | rtl")->default_val("functional");
  render->add_option("--out", ra.out, "PNG of the last frame (frame-numbered files with --all-frames)");
  render->add_flag("--all-frames", ra.all_frames, "Write every frame: OUT becomes NAME_0000.png, ...");
  render->add_option("--report", ra.report, "JSON report file");
  render->add_option("--diff", ra.diff, "Heat map of chip vs golden (PNG)");
  render->add_flag("--no-golden", ra.no_golden, "Skip the golden model and the comparison");
  render->add_flag("--check", ra.check, "Exit with 2 when the image breaks the error bound of docs/arithmetic.md");
  render->add_option("--memory-mib", ra.memory_mib, "Video memory of the board")->default_val(4);

  std::string ca, cb;
  std::optional<std::string> cdiff;
  int cthreshold = 1;
  bool cjson = false;
  CLI::App* cmp = app.add_subcommand("compare", "Compare two PNG images: error per channel, PSNR, SSIM, edges vs interiors");
  cmp->add_option("a", ca, "First image")->required();
  cmp->add_option("b", cb, "Second image (the reference)")->required();
  cmp->add_option("--diff", cdiff, "Write a heat map of the difference");
  cmp->add_option("--threshold", cthreshold, "Count pixels whose largest channel error exceeds this")->default_val(1);
  cmp->add_flag("--json", cjson, "Print JSON");

  rg1::cli::GoldenArgs ga;
  CLI::App* golden = app.add_subcommand("golden", "Render a scene with the golden model alone");
  golden->add_option("scene", ga.scene, "Scene file (JSON)")->required();
  golden->add_option("--out", ga.out, "PNG output")->required();
  golden->add_option("--mode", ga.mode, "spec | ideal")->default_val("spec");
  golden->add_option("--shading", ga.shading, "flat | gouraud | phong (default: the scene's)");
  golden->add_option("--aa", ga.aa, "none | grid2x2 | grid4x4 | rotated4 | random | quincunx (default: the scene's)");
  golden->add_option("--samples-per-axis", ga.samples_per_axis, "Ideal mode's dense pattern")->default_val(8);
  golden->add_option("--frame", ga.frame, "Frame index")->default_val(0);

  CLI11_PARSE(app, argc, argv);
  try {
    if (render->parsed()) return rg1::cli::render_command(ra, std::cout);
    if (cmp->parsed()) return rg1::compare_main(ca, cb, cdiff, cthreshold, std::cout, cjson);
    if (golden->parsed()) return rg1::cli::golden_command(ga, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "rg1: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
