// Each rg1 subcommand lives in its own file and registers itself on the app through one of
// these functions, so adding a subcommand touches only its own file and the list in rg1.cpp.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace rg1::cli {

struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;  // called when `app` was the parsed subcommand
};

Subcommand add_render(CLI::App& app);   // render_command.cpp
Subcommand add_compare(CLI::App& app);  // compare_command.cpp
Subcommand add_golden(CLI::App& app);   // golden_command.cpp
Subcommand add_replay(CLI::App& app);   // capture_command.cpp
Subcommand add_dump(CLI::App& app);     // capture_command.cpp
Subcommand add_quality(CLI::App& app);  // quality_command.cpp
Subcommand add_diff(CLI::App& app);     // diff_command.cpp
Subcommand add_sweep(CLI::App& app);    // sweep_command.cpp
Subcommand add_sweep_merge(CLI::App& app);  // sweep_command.cpp
Subcommand add_chip(CLI::App& app);     // chip_options.cpp
Subcommand add_trace(CLI::App& app);    // trace_command.cpp
Subcommand add_calibrate(CLI::App& app);  // calibrate_command.cpp

}  // namespace rg1::cli
