// Reading runs back: the frame and region table of a report or a Chrome trace (`rg1 trace
// summary`), and what changed unit by unit between two reports (`rg1 trace diff`).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rg1::traces {

struct SummaryRow {
  std::string label, kind, limiter, next;
  uint32_t frame = 0;
  double begin_ms = 0, end_ms = 0;
  uint64_t cycles = 0;
  double limiter_pct = 0, next_pct = 0, margin_pct = 0;
  uint64_t vsync_wait_cycles = 0;
  uint64_t triangles = 0, samples = 0, bytes = 0;
  bool has_stats = false;  // a trace's frame slices carry only their span
};

struct Summary {
  std::vector<SummaryRow> frames, regions;
  std::vector<std::pair<std::string, uint64_t>> bytes;  // per memory client, the whole run
  double seconds = 0;                                   // the run's simulated time
  uint64_t vsync_waits = 0, vsync_wait_cycles = 0;
  // Sums over the regions, to check against the report: busy cycles per unit.
  std::vector<std::pair<std::string, uint64_t>> region_busy;
};

// A JSON report (rg1 render --report) or a Chrome trace (rg1 render --trace); throws
// std::runtime_error for anything else.
Summary summarize(const nlohmann::json& doc);
std::string summary_text(const Summary& s);
nlohmann::json summary_json(const Summary& s);

// Two reports: the change in mean frame time, then each unit's busy, starved, blocked and
// memory-wait cycles per frame, sorted by how much the unit's own work changed (the change that
// moves the frame time when that unit limits it).
std::string diff_text(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace rg1::traces
