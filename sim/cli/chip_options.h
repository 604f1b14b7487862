// The chip options every simulating subcommand shares, made from the registry of tunables
// (sim/render/tunables.h): --chip FILE|PRESET, one --NAME option per tunable (--clock-mhz,
// --pipes, --memory-mib, ...) and, where the subcommand has no --set of its own, --set key=value.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "sim/render/render.h"

namespace rg1::cli {

struct ChipArgs {
  std::optional<std::string> chip;                              // --chip
  std::vector<std::pair<std::string, std::string>> options;     // --clock-mhz 66 as {clock_mhz, 66}
  std::vector<std::string> sets;                                // --set key=value
};

// Adds the options to `c`; with_set false for sweep, whose --set takes lists of values.
void add_chip_options(CLI::App* c, const std::shared_ptr<ChipArgs>& a, bool with_set = true);

// The chip they describe, applied in this order onto `base`: the --chip file, the named
// options, the --set values; then the rules between parameters are checked.
render::RenderOptions chip_options(const ChipArgs& a, render::RenderOptions base = {});

// What every report carries so it can be reproduced and compared: the project version, the
// CRC-32 of the input file ("scene_crc32", "capture_crc32") and the full effective configuration.
void add_provenance(nlohmann::json& rep, const std::string& input_kind, const std::string& input_path,
                    const render::RenderOptions& o);

// zlib's CRC-32 of a file's bytes, as 8 hex digits; throws when it cannot be read.
std::string file_crc32(const std::string& path);

}  // namespace rg1::cli
