// Parameter sweeps: the cartesian product of a few chip and scene parameters, each point an
// independent simulation. Points are numbered, a shard k/n takes the points i with i % n == k-1,
// and each point is its own result file, so GNU Parallel or a Slurm job array can run the
// shards anywhere and a merge step puts the table together (no scheduler of our own).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/render/render.h"
#include "sim/scene/scene.h"

namespace rg1::render {

struct SweepAxis {
  std::string name;                 // one of sweep_parameters()
  std::vector<std::string> values;  // as written after '='
};

// The parameters a sweep can vary, with the values each takes, for --help and errors.
const std::vector<std::pair<std::string, std::string>>& sweep_parameters();

// "pipes=1,2,4" -> {pipes, {1, 2, 4}}; throws std::invalid_argument naming what is wrong.
SweepAxis parse_axis(const std::string& spec);
size_t sweep_size(const std::vector<SweepAxis>& axes);
// Point i: the first axis varies slowest.
std::map<std::string, std::string> sweep_point(const std::vector<SweepAxis>& axes, size_t index);
// Applies one point to a copy of the scene and options; throws std::invalid_argument for a value
// the parameter does not take.
void apply_point(const std::map<std::string, std::string>& point, scene::Scene& s, RenderOptions& o);

// Renders one point on the chip `chip` (its tunables; approx fidelity, swap interval 0 unless
// the point sets it) and returns its result: the parameters, the effective configuration,
// cycles, simulated frame time, wall time, real-time factor, per-unit busy share and, with
// `golden`, the error against the golden model's spec mode. A point that cannot run (the
// buffers do not fit the board, a rule between parameters broken) has "status": "failed" and
// its "error". With ideal_samples_per_axis > 0 it also holds "ideal": the error against the
// golden model's ideal image (per-pixel Phong, exact depth, that many samples per pixel axis),
// the same reference for every AA mode, format and fog mode (rg1 sweep-merge --pareto).
nlohmann::json run_point(const scene::Scene& base, const RenderOptions& chip, const std::map<std::string, std::string>& point,
                         size_t index, bool golden, int ideal_samples_per_axis = 0);

// "k/n" with 1 <= k <= n.
std::pair<size_t, size_t> parse_shard(const std::string& spec);

scene::AAMode parse_aa_mode(const std::string& s);
// The jitter table RANDOM anti-aliasing uses when a scene has none: 4 well-spread offsets in
// 1/16 px (hardware has no random generator; the table is loaded through registers).
void ensure_jitter(scene::Scene& s);
scene::Shading parse_shading(const std::string& s);

}  // namespace rg1::render
