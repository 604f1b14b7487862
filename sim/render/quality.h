// Error against run time, the architect's table: one scene rendered in several configurations
// (shading, AA, depth and colour formats, fog placement), each compared with the ideal image
// (golden model: per-pixel Phong, exact depth, dense supersampling), beside the wall time of
// the golden model and, where the chip has the feature, the chip's cycles and its own error.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/compare/metrics.h"
#include "sim/render/render.h"
#include "sim/scene/scene.h"

namespace rg1::render {

struct QualityRow {
  std::string name;            // e.g. "gouraud aa=rotated4 z16 rgba8888 fog=vertex"
  Comparison golden_vs_ideal;  // the configuration as the golden spec mode renders it
  double golden_wall_seconds = 0;
  bool chip_has_it = false;
  std::string chip_missing;    // why not, when !chip_has_it
  std::optional<Comparison> chip_vs_ideal;
  uint64_t chip_cycles = 0;    // approx fidelity, swap interval 0
  double chip_frame_ms = 0;
  double chip_wall_seconds = 0;
};

struct QualityTable {
  std::string scene;
  int ideal_samples_per_axis = 8;
  double ideal_wall_seconds = 0;
  std::vector<QualityRow> rows;
};

struct QualityOptions {
  int ideal_samples_per_axis = 8;
  bool run_chip = true;
  // The chip the rows run on (its tunables; fidelity and swap interval are set per row). The
  // board has 16 MiB so every AA mode fits.
  RenderOptions chip = [] {
    RenderOptions o;
    o.memory_bytes = 16u << 20;
    return o;
  }();
  std::function<void(const QualityRow&)> on_row;  // progress, called after each row
};

QualityTable quality_table(const scene::Scene& s, const QualityOptions& o);

}  // namespace rg1::render
