// rg1 calibrate: fits the cost tables of the units that have an RTL twin to the RTL's busy cycles.
//
// Each unit's busy cycles in approx are linear in its cost parameters (the recorder charges
// cycles = sum of parameter x work count, docs/timing.md), so one approx run per parameter with
// that parameter one higher measures the work count it multiplies, exactly, with no extra
// instrumentation. The fit then minimises the sum over the training scenes of the squared
// relative error of each unit's busy cycles (every scene weighs the same, whatever its size),
// first in real numbers, then over the whole-number neighbours of that solution (the cost
// tables are whole cycles), so it is deterministic and reviewable.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/render/render.h"
#include "sim/render/tunables.h"

namespace rg1::calibrate {

// FitGroup::unit of the fog unit, which works beside the Z unit (TimingResult::fog_busy_cycles).
constexpr int kFogUnit = -1;

// The parameters one unit's cost model is fitted with, and the unit whose busy cycles they set.
struct FitGroup {
  const char* rtl_unit;               // name in --rtl (sim/render/rtl_units.h)
  int unit;                           // sc::Unit, or kFogUnit
  std::vector<const char*> params;    // tunables (sim/render/tunables.cpp)
};
const std::vector<FitGroup>& fit_groups();

// Tunables with a few allowed values that change the memory model's structure (not a cost per
// work item, so not linear): each allowed value is run on the training scenes and the one with
// the least worst-scene error of the memory's busy cycles is kept.
const std::vector<const char*>& memory_choices();

// One unit on one training scene: the RTL's busy cycles, approx's under the current parameters
// theta0 and the work count each parameter multiplies.
struct Row {
  double rtl, base;
  std::vector<double> work;
};
// The whole-number parameters (within each tunable's range) that minimise the worst relative
// error over the rows, near the real least-squares solution; parameters no row has work for, or
// that cannot be told apart from another (collinear work), keep their theta0.
std::vector<uint32_t> fit_unit(const std::vector<Row>& rows, const std::vector<uint32_t>& theta0,
                               const std::vector<const render::Tunable*>& t);

// One scene's figures under one set of parameters.
struct SceneFigures {
  std::string scene;
  std::vector<uint64_t> rtl, approx;  // per fit group: busy cycles
  // The controller's busy cycles in the rtl run and the memory model's in the approx run (both
  // runs' own, as for the units: the frame follows them).
  uint64_t memory_rtl = 0, memory_approx = 0;
  uint64_t frame_rtl = 0, frame_approx = 0;    // total cycles
};

struct Calibration {
  std::vector<std::pair<std::string, uint32_t>> before, after;  // fitted and chosen parameters' values
  std::vector<SceneFigures> train_before, train_after, hold_before, hold_after;
};

// Runs the scenes (rtl for the ground truth, approx for the work counts) on `base` and fits.
// Progress lines go to `log`. Throws on unreadable scenes or failed renders.
Calibration calibrate(const std::vector<std::string>& train, const std::vector<std::string>& hold_out,
                      const render::RenderOptions& base, std::ostream& log);

// base with the fitted values applied.
render::RenderOptions apply(const Calibration& c, render::RenderOptions base);

// The chip file: every tunable that differs from the default board, the fitted ones always, and
// the tables under "_calibration" (a comment key, chip_file.h).
nlohmann::json chip_json(const Calibration& c, const render::RenderOptions& base, const std::string& name);

// The per-unit error tables, before and after, training then held-out scenes.
void print_tables(std::ostream& out, const Calibration& c);

// (approx - rtl) / rtl in %, 0 when rtl is 0.
double error_pct(uint64_t approx, uint64_t rtl);

}  // namespace rg1::calibrate
