// Chip configuration files: a JSON object whose keys are the tunables of sim/render/tunables.h,
// e.g. {"name": "rg1-125-4p", "doc": "...", "clock_mhz": 125, "pipes": 4, "memory_bus_bits": 128}.
// Keys not given keep their defaults; keys starting with '_' are comments. Named presets live in
// the project's chips/ folder and load by name. Errors are scene::SceneError with
// file:line:column, like scene files.
#pragma once

#include <string>
#include <vector>

#include "sim/render/render.h"

namespace rg1::render {

// The presets in chips/, by name (file name without .json), sorted.
std::vector<std::string> chip_presets();

// `file_or_name` is a path (contains '/' or ends in .json) or a preset name. Applies its values
// on top of `o` and checks the rules between parameters.
void load_chip(const std::string& file_or_name, RenderOptions& o);
// The same from text, `path_for_messages` naming it in errors.
void parse_chip(const std::string& text, const std::string& path_for_messages, RenderOptions& o);

}  // namespace rg1::render
