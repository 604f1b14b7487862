// The rg1 subcommands as functions, so tests can run them without a process.
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rg1::cli {

struct RenderArgs {
  std::string scene;
  std::string fidelity = "approx";
  std::optional<std::string> out, report, diff, capture;
  bool all_frames = false;
  bool no_golden = false;
  bool check = false;
  int memory_mib = 4;
  std::optional<std::string> rtl;      // rtl fidelity: RTL unit names, comma-separated
  // approx fidelity
  std::optional<std::string> trace;    // Chrome/Perfetto JSON
  std::optional<std::string> trace_csv;  // the same counter samples as CSV
  std::optional<std::string> wave;     // rtl: FST of every RTL unit's signals, one file per unit
  std::optional<std::string> vcd;      // approx, rtl: sc_trace VCD of unit states and FIFO levels
  uint64_t trace_interval = 1000;      // cycles between counter samples
  std::optional<int> swap_interval;    // overrides the scene's
  double clock_mhz = 100.0;
  int pipes = 1;
  int batch_triangles = 8;
};

struct GoldenArgs {
  std::string scene, out;
  std::string mode = "spec";
  std::optional<std::string> shading, aa;
  int samples_per_axis = 8;
  int frame = 0;
};

// Exit codes: 0 done, 1 error (message on stderr via exception), 2 error bound broken (--check).
// Every number in a JSON document by its path ("units.zunit.busy", "rows[3].chip_cycles"):
// what rg1 diff compares.
void flatten_numbers(const nlohmann::json& j, const std::string& at, std::map<std::string, double>& out);

// Merges the point_<i>.json files of sweep shards into one CSV; 2 when points are missing.
int sweep_merge(const std::vector<std::string>& dirs, const std::string& csv);

int render_command(const RenderArgs& a, std::ostream& out);
int golden_command(const GoldenArgs& a, std::ostream& out);

}  // namespace rg1::cli
