// The interpolator's RTL (rtl_model/rtl/rg1_raster.sv), verilated and stepped clock by clock in
// a plain C++ loop. The environment the RTL leaves outside (setup handing triangles over, the
// pixel pipe taking samples, with their back-pressure) is modelled here. Implements
// core::Rasterizer, so it stands in for SpanWalker (rtl_model/core/raster_if.h). Verilator's
// headers stay inside raster_rtl.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rtl_model/core/raster_if.h"

namespace rg1::rtl {

// The unit's surroundings. Stalls are drawn from a seeded generator, so a run replays exactly.
struct RasterRtlEnv {
  // Chance per cycle, in 1/256, that setup has no triangle ready (in_stall) and that the pixel
  // pipe is not ready for a sample (out_stall). 0: never; 256: always.
  uint32_t in_stall = 0, out_stall = 0;
  uint64_t seed = 1;
};

// One sample as the unit's output port gives it.
struct RasterSample {
  int x = 0, y = 0;
  uint32_t job = 0;                      // index of the job it belongs to
  bool first = false, last = false;      // first / last sample of its span
  int64_t plane[core::kPlaneCount] = {};  // plane values at the sample, kPlaneExtraBits fraction
};

struct RasterRtlStats {
  uint64_t cycles = 0;        // from the first triangle offered until the unit is idle again
  uint64_t first_sample = 0;  // cycle of the first sample's handshake, counted from 0
  uint64_t spans = 0, samples = 0;
};

// The unit's fixed timing (docs/rtl.md, rg1_raster.sv): clocks from a triangle's handshake to
// its first sample on the output when its first row is covered, with DivBitsPerCycle = 4.
constexpr uint64_t kRasterLatency = 21;

class RasterRtl final : public core::Rasterizer {
 public:
  // The RTL's bounding box coordinates are 12 bits: triangles need 0 <= bbox < 4096
  // (the viewport is at most 2048 pixels).
  static constexpr int kMaxCoord = 4095;

  explicit RasterRtl(const RasterRtlEnv& env = {});
  ~RasterRtl() override;
  RasterRtl(const RasterRtl&) = delete;
  RasterRtl& operator=(const RasterRtl&) = delete;

  void set_env(const RasterRtlEnv& env);
  const RasterRtlEnv& env() const;

  // Streams the jobs through the unit back to back and clocks it until it is idle. Appends the
  // spans to `spans` (rebuilt from the samples: start values from the span's first sample) and,
  // when `samples` is given, every sample to it. Throws std::invalid_argument (before running
  // anything) for a bounding box outside [0, kMaxCoord], an offset outside 0..15, or planes
  // without a positive area2, std::runtime_error if the unit stops making
  // progress or its output breaks the span order.
  RasterRtlStats run(const core::RasterJob* jobs, size_t n, std::vector<core::RasterSpan>& spans,
                     std::vector<RasterSample>* samples = nullptr);

  // core::Rasterizer: run() without the samples; r.cycles = the RTL's clocks.
  void walk(const core::RasterJob* jobs, size_t n, std::vector<core::RasterSpan>& out,
            core::RasterResult& r) override;

  uint64_t cycles() const;  // clocks since construction, reset excluded

  // Writes an FST waveform of every following cycle into `path`, time in this unit's clocks
  // (rtl_model/rtl/fst_wave.h). Throws std::runtime_error naming the path if it cannot be written.
  void trace_to(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rg1::rtl
