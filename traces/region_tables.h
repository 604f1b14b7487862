// Per-frame and per-region statistics as tables: the JSON the report and the trace carry, the
// gem5-style text dump (`rg1 render --stats FILE`), and the limiting unit of each.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rtl_model/sc/region_stats.h"
#include "rtl_model/sc/timing_snapshot.h"

namespace rg1::traces {

// The unit (memory included) with the most cycles of its own work in a stretch, the one after
// it, and the margin between them in percent of the stretch: a unit at 97 % with the next at
// 50 % limits the stretch by 47 points.
struct Limiter {
  std::string unit, next;  // kNoUnit where no unit is left with work of its own
  double pct = 0, next_pct = 0, margin_pct = 0;
};
// What a stretch in which no unit has work of its own (a swap waiting for the pipeline to
// drain) names as its limiter, and what a stretch in which only one unit worked names as the
// next: no unit, rather than whichever sorts first at 0 %. Every reader (the text summary, the
// HTML report, the report's and the trace's JSON, the stats dump) shows this decision.
inline constexpr const char* kNoUnit = "-";
// busy[u]: each unit's busy cycles; mem_busy: the memory's; span: the stretch's cycles.
Limiter limiter_of(const uint64_t (&busy)[sc::kUnitCount], uint64_t mem_busy, uint64_t span);

// One stretch of a run in the common shape of frames and regions.
struct StretchStats {
  std::string label;         // "frame 0", "draw 3"
  std::string kind;          // "frame", "draw", "clear", "resolve", "swap"
  uint32_t frame = 0;
  uint64_t begin_ps = 0, end_ps = 0, cycles = 0;
  sc::UnitTimes unit[sc::kUnitCount];
  uint64_t mem_busy_cycles = 0;
  uint64_t mem_bytes[sc::kClientCount] = {}, mem_row_misses[sc::kClientCount] = {};
  std::array<uint32_t, regs::COUNTER_COUNT> work{};
  uint32_t vsync_waits = 0;
  uint64_t vsync_wait_cycles = 0;
  Limiter limiter;
};

StretchStats region_stats(const sc::RegionRecord& r);
// Frame n: from flip n-1 (or the counter reset) to flip n, as the difference of two snapshots.
StretchStats frame_stats(uint32_t frame, const sc::TimingSnapshot& from, const sc::TimingSnapshot& to);
// Every frame of a run from its flip snapshots.
std::vector<StretchStats> frames_of(const std::vector<sc::TimingSnapshot>& at_flips);

nlohmann::json to_json(const StretchStats& s);
// gem5's stats.txt shape: "name  value  # doc", one block per stretch, prefixed by its label.
std::string stats_text(const std::vector<StretchStats>& frames, const std::vector<StretchStats>& regions);

}  // namespace rg1::traces
