// The approx fidelity's figures for people: report JSON fields and the printed summary lines.
#pragma once

#include <ostream>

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

}  // namespace rg1::render
