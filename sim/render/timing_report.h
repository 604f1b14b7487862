// The approx fidelity's figures for people: report JSON fields and the printed summary lines.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/render/render.h"

namespace rg1::render {

// Adds total_cycles, chip_seconds, real_time_factor, per-unit busy/starved/blocked, FIFOs,
// memory traffic per client, frame times and swap figures to a report.
void add_timing_json(nlohmann::json& rep, const TimingResult& t);

// Per frame and per region (draw, clear, resolve, swap), gem5's stats.txt shape (--stats FILE).
std::string stats_text(const TimingResult& t);

// "  cycles ..." and the lines after it.
void print_timing(std::ostream& out, const TimingResult& t);

// The unit with the highest busy-plus-blocked share, memory included: where a frame's time goes.
std::string bottleneck(const TimingResult& t);

// The rtl fidelity's check of the cost models: per RTL unit, its busy cycles in the rtl run
// against the cost model's in the approx run of the same scene, and the frame's total; errors
// are the cost model's, (approx − rtl) / rtl. Wall time and simulated cycles per wall second of
// both runs show what the RTL costs.
struct RtlComparison {
  struct Row {
    std::string unit;
    uint64_t rtl = 0, approx = 0;
    double error_pct = 0;
  };
  std::vector<Row> units;  // the RTL units that ran, in pipeline order
  Row total;               // "frame": total cycles
  double rtl_wall_seconds = 0, approx_wall_seconds = 0;
  double rtl_cpu_seconds = 0, approx_cpu_seconds = 0;  // printed, not in the report (render.h)
  double rtl_cycles_per_second = 0, approx_cycles_per_second = 0;
};

// Empty (no units, zero totals) unless `r` is an rtl run with its approx reference.
RtlComparison compare_rtl(const RenderResult& r);
// The "rtl_vs_approx" object of a report.
nlohmann::json to_json(const RtlComparison& c);
// The table on the terminal, "  rtl/approx ..." and one line per unit.
void print_rtl_comparison(std::ostream& out, const RtlComparison& c);

}  // namespace rg1::render
