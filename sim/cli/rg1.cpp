// rg1: the command-line tool. Subcommands register themselves (subcommand.h); this file only
// lists them, parses, and turns exceptions into one clear line and exit code 1.
#include <iostream>
#include <vector>

#include "sim/cli/subcommand.h"

int main(int argc, char** argv) {
  CLI::App app{"RG-1: a model of a late-1990s fixed-function graphics chip"};
  app.require_subcommand(1);
  const std::vector<rg1::cli::Subcommand> subs = {
      rg1::cli::add_render(app),
      rg1::cli::add_compare(app),
      rg1::cli::add_golden(app),
      rg1::cli::add_replay(app),
      rg1::cli::add_dump(app),
      rg1::cli::add_quality(app),
      rg1::cli::add_diff(app),
      rg1::cli::add_sweep(app),
      rg1::cli::add_sweep_merge(app),
      rg1::cli::add_chip(app),
      rg1::cli::add_trace(app),
      rg1::cli::add_calibrate(app),
  };
  CLI11_PARSE(app, argc, argv);
  try {
    for (const auto& s : subs)
      if (s.app->parsed()) return s.run();
  } catch (const std::exception& e) {
    std::cerr << "rg1: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
