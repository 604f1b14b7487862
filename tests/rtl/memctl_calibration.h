// Calibration of the approx model's memory charge against the SDRAM controller RTL, on real
// traffic: a scene runs on the functional chip, and every span's Z read, Z write and colour
// write and every clear become bursts at the addresses the chip touched, in the order it touched
// them. The same run feeds the approx model's WorkRecorder, whose per-batch memory_cycles() is
// what approx charges for that traffic. docs/rtl.md ("Memory controller: calibration") quotes
// the figures of rg1_memctl_calibrate.
#pragma once

#include <cstdint>
#include <vector>

#include "rtl_model/mem/traffic.h"
#include "rtl_model/sc/timing_config.h"
#include "sim/scene/scene.h"

namespace rg1::calib {

struct ApproxCharge {
  uint64_t words = 0;   // sum over batches and clients of ceil(bytes / bus_bytes)
  uint64_t misses = 0;  // DramPages row misses
  uint64_t cycles = 0;  // sum of memory_cycles(): words + row_miss_cycles * misses
  uint64_t port_words[mem::kPortCount] = {};  // words by controller port (Z read, Z write, colour write)
};

struct CapturedTraffic {
  std::vector<mem::Burst> bursts;  // functional order; Z read, Z write, colour write, clears
  ApproxCharge approx;             // the same clients, as approx charges them
  uint64_t approx_all_cycles = 0;  // every client approx charges (vertex, host too)
  uint64_t spans = 0, clears = 0;
};

// Runs every frame of the scene on the functional chip. Throws what the scene loader and the
// driver throw for bad input.
CapturedTraffic capture(const scene::Scene& s, const sc::TimingConfig& cfg);

// How the bursts are offered to the controller.
//   window 1: in functional order, each once the one before is granted (the approx page
//             model's order, so row misses must agree exactly);
//   window W: each port offers its bursts in order as soon as the burst W places earlier in
//             functional order was granted: the clients run up to W bursts apart, and
//             arbitration interleaves them.
struct PlayResult {
  mem::DriveStats st;
  uint64_t words = 0;  // words moved (the transfer cycles)
};
PlayResult play(mem::MemCtlModel& m, const std::vector<mem::Burst>& bursts, uint32_t window,
                uint32_t memory_bytes);

}  // namespace rg1::calib
