// The rg1 subcommands as functions, so tests can run them without a process.
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/cli/chip_options.h"

namespace rg1::cli {

struct RenderArgs {
  std::string scene;
  std::string fidelity = "approx";
  std::optional<std::string> out, report, diff, capture;
  bool all_frames = false;
  bool validate = false;
  bool no_golden = false;
  bool check = false;
  std::optional<std::string> rtl;      // rtl fidelity: RTL unit names, comma-separated
  ChipArgs chip;  // --chip, --set and one option per tunable (--clock-mhz, --pipes, --memory-mib, ...)
  // approx fidelity
  std::optional<std::string> trace;    // Chrome/Perfetto JSON
  std::optional<std::string> trace_csv;  // the same counter samples as CSV
  std::string trace_select;            // track / column prefixes to keep
  std::optional<std::string> stats;    // per-frame and per-region statistics, gem5 stats.txt style
  std::optional<std::string> wave;     // rtl: FST of every RTL unit's signals, one file per unit
  std::optional<std::string> vcd;      // approx, rtl: sc_trace VCD of unit states and FIFO levels
  std::optional<std::string> html;     // the HTML report (sim/report/html_report.h)
  uint64_t trace_interval = 1000;      // cycles between counter samples
  std::optional<int> swap_interval;    // overrides the scene's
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

struct SweepArgs {
  std::string scene;
  std::vector<std::string> sets;
  std::string shard = "1/1";
  std::string out_dir;
  bool no_golden = false;
  bool keep_going = false;  // exit 0 even when points failed
  int jobs = 1;             // points at once, each in its own process (-j)
  int ideal_samples = 0;    // > 0: also the error against the ideal, N x N samples per pixel
  std::optional<size_t> point;  // run this point alone (the child of a parallel sweep)
  ChipArgs chip;            // the chip every point starts from (--chip, --clock-mhz, ...)
};

// Exit codes of sweep and sweep-merge beyond 0 and 1.
constexpr int kExitPointsMissing = 2;  // the merge found gaps in the point numbering
constexpr int kExitPointsFailed = 3;   // points ran and failed (without --keep-going)

// Runs the points of one shard not yet in out_dir, one point_<i>.json each (written whole, so
// an interrupted sweep resumes where it stopped); kExitPointsFailed when any point failed.
int sweep_command(const SweepArgs& a, std::ostream& out);
// Merges the point_<i>.json files of sweep shards into one RFC 4180 CSV with a status column
// (ok, failed); kExitPointsMissing when points are missing, else kExitPointsFailed when some
// failed and not keep_going.
// With `pareto` a prefix, also PREFIX.csv and PREFIX.svg: the Pareto front of the error against
// the ideal versus simulated frame time (points of a sweep run with --ideal).
// With `html` a path, also one self-contained HTML page: the error-against-frame-time chart and
// the points (sim/report/html_report.h).
int sweep_merge(const std::vector<std::string>& dirs, const std::string& csv, bool keep_going, std::ostream& out,
                const std::string& pareto = "", const std::string& html = "");

struct DiffArgs {
  std::string a, b;
  bool all = false;
  std::string filter;
};

int render_command(const RenderArgs& a, std::ostream& out);
// Two reports side by side: first the configuration values that differ (chip tunables,
// version, input CRC-32), then every other number that differs, with its change.
int diff_command(const DiffArgs& d, std::ostream& out);
int golden_command(const GoldenArgs& a, std::ostream& out);

}  // namespace rg1::cli
