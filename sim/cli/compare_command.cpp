#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "sim/cli/subcommand.h"
#include "sim/compare/compare_cli.h"

namespace rg1::cli {

Subcommand add_compare(CLI::App& app) {
  struct Args {
    std::string a, b;
    std::optional<std::string> diff;
    int threshold = 1;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand("compare", "Compare two PNG images: error per channel, PSNR, SSIM, edges vs interiors");
  c->add_option("a", args->a, "First image")->required();
  c->add_option("b", args->b, "Second image (the reference)")->required();
  c->add_option("--diff", args->diff, "Write a heat map of the difference");
  c->add_option("--threshold", args->threshold, "Count pixels whose largest channel error exceeds this")->default_val(1);
  c->add_flag("--json", args->json, "Print JSON");
  return {c, [args] { return compare_main(args->a, args->b, args->diff, args->threshold, std::cout, args->json); }};
}

}  // namespace rg1::cli
