// Rendering a scene through driver and chip in one of the fidelities, with everything a report
// needs: the frames scanout showed, the chip's counters, the driver's statistics, wall time.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "driver/device.h"
#include "rtl_model/sc/flip_log.h"
#include "rtl_model/mem/memctl_if.h"
#include "rtl_model/sc/timed_unit.h"
#include "rtl_model/sc/timing_config.h"
#include "rtl_model/sc/region_stats.h"
#include "rtl_model/sc/timing_snapshot.h"
#include "sim/compare/image.h"
#include "sim/scene/scene.h"

namespace rg1::render {

enum class Fidelity { Functional, Approx, Rtl };

Fidelity parse_fidelity(const std::string& name);  // throws std::invalid_argument
const char* fidelity_name(Fidelity f);

struct RenderOptions {
  Fidelity fidelity = Fidelity::Functional;
  uint32_t memory_bytes = 4u << 20;
  uint32_t vertex_cache_entries = 16;  // post-T&L cache; changes work and time, not the image
  int fault_color_bias_lsb = 0;  // fault injection, for tests of the error bound
  std::string capture_path;      // non-empty: record every host access into this .rg1cap file
  bool validate = false;         // a driver::ValidatingMmio between driver and chip (rg1 render --validate)
  std::optional<int> swap_interval;  // overrides the scene's (0: benchmarks measure busy time alone)
  sc::TimingConfig timing;       // approx: clock, FIFOs, cost models, memory, bus, display
  std::string trace_path;        // approx: non-empty: write a Chrome/Perfetto JSON trace here
  std::string csv_path;          // approx: non-empty: write the counter samples as CSV here
  std::string trace_select;      // approx: comma-separated track / column prefixes (empty: all)
  std::string vcd_path;          // approx, rtl: non-empty: a VCD of unit states and FIFO levels (*.vcd)
  std::string wave_path;         // rtl: non-empty: an FST of each RTL unit's signals (rtl_units.h)
  // approx: > 0 keeps up to this many counter samples of the run, evenly thinned, in
  // TimingResult::samples (traces/timeline.h), for a whole-run timeline (rg1 render --html).
  size_t keep_samples = 0;
  // rtl: the RTL units to run inside approx, by name (sim/render/rtl_units.h); empty: all.
  std::vector<std::string> rtl_units;
  // approx: unit implementations that keep their own time, in place of C++ cores and of their
  // units' cost models (not owned). The rtl fidelity fills it from rtl_units.
  std::vector<sc::TimedUnit*> timed_units;
  // Each frame scanout showed, in order, as it is shown: on the caller's stack, never inside
  // the SystemC kernel, so it may throw, compare with the golden model or write files.
  std::function<void(int frame, const Image&)> on_frame;
  // false: RenderResult::frames keeps only the last frame, so memory stays flat however many
  // frames a scene has (a 640x480 frame is 1.2 MB); per-frame work goes through on_frame.
  bool keep_frames = true;
  // approx, rtl: false: TimingResult keeps only the flip summary, the last few flips and no
  // per-frame snapshots or regions, so memory stays flat over frames; what the per-frame and
  // per-region parts of a report (add_timing_json, stats_text) need is kept only with true.
  bool keep_history = true;
  // approx: a pin-level SDRAM controller that times the memory traffic in place of the memory
  // cost model (not owned; null: the cost model). The rtl fidelity sets it for "memory".
  mem::MemCtlModel* memory_model = nullptr;
};

// What the approx fidelity measured. Times are simulated unless named wall.
struct TimingResult {
  double clock_hz = 0;
  uint64_t total_cycles = 0;     // reset until the chip went quiet after the last command
  double chip_seconds = 0;
  double real_time_factor = 0;   // chip_seconds / wall_seconds (the run's: start-up not counted)
  sc::TimingSnapshot end;        // every timing counter at that moment, 64-bit
  sc::FlipSummary flip_summary;                    // every flip's, kept or not
  std::vector<sc::FlipRecord> flips;               // every flip with keep_history, else the last few
  std::vector<sc::TimingSnapshot> flip_snapshots;  // every counter at each flip (keep_history only)
  std::vector<sc::RegionRecord> regions;           // per draw, clear, resolve and swap (keep_history only)
  std::vector<sc::TimingSnapshot> samples;         // RenderOptions::keep_samples of them, the last at `end`
  uint64_t host_bus_ps = 0;      // time the host spent on bus transfers
  uint64_t trace_events = 0;
  // The simulation's wall time: from the kernel's first step to the chip going quiet, without
  // start-up (kernel context, modules, video memory) and without the tool's frame reads and
  // sink; RenderResult::wall_seconds adds start-up.
  double wall_seconds = 0;
  // The same stretch's CPU time (the kernel runs every thread of the model on the caller's):
  // what speed ratios compare on a loaded machine, where a few milliseconds of wall time are
  // mostly waiting for a core. Printed, not reported.
  double cpu_seconds = 0;
  uint64_t fog_busy_cycles = 0;  // the fog unit's, which works beside the Z unit (no stage of its own)
  uint64_t resolve_busy_cycles = 0;  // the AA resolves', part of colour write's busy cycles
};

struct RenderResult {
  std::vector<Image> frames;                   // what scanout showed after each swap (the last only without keep_frames)
  size_t frame_count = 0;                      // swaps scanout showed, kept or not
  std::map<std::string, uint64_t> counters;    // chip counters by name, read over the bus
  driver::DriverStats driver;
  uint32_t bus_errors = 0;
  uint32_t memory_used = 0;
  // The render alone, no loading, frame reads or comparing; approx and rtl: start-up (kernel,
  // modules, video memory) included, TimingResult::wall_seconds is the run without it.
  double wall_seconds = 0;
  std::optional<TimingResult> timing;          // approx and rtl
  // rtl only: the RTL units that ran, and the same scene in approx, so the cost models' error
  // against the RTL shows (timing_report.h, compare_rtl).
  std::vector<std::string> rtl_units;
  std::optional<TimingResult> approx_reference;
};

// Out of video memory, said the way the scene's author can act on it: at the scene's viewport
// or the mesh's definition (file:line:column), with the bytes needed and the --memory-mib that
// would fit them, or that no board does. Every caller (render, sweep, quality, calibrate) gets
// it from render_scene, so none words it again.
struct SceneOutOfMemory : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws std::runtime_error (driver errors, fidelities not built) with a message for the user,
// SceneOutOfMemory where the driver ran out of video memory.
RenderResult render_scene(const scene::Scene& s, const RenderOptions& opt);

}  // namespace rg1::render
