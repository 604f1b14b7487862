// The AA resolve as a swappable part: at a SWAP under supersampling, every pixel's samples are
// read from the sample planes, filtered (box, or quincunx's 1/2 centre + 1/8 per corner) and
// written to the display buffer in the colour format (docs/arithmetic.md, Supersampling). The
// C++ core (ResolveUnitCore, below) and the verilated RTL (rtl::ResolveUnitRtl,
// rtl_model/rtl/resolve_rtl.h) both implement it, so the command processor takes either
// (docs/rtl.md, "AA resolve").
#pragma once

#include <cstdint>

#include "rtl_model/core/memory.h"
#include "rtl_model/core/samples.h"

namespace rg1::core {

// One frame's resolve, as the command processor decodes it from the registers at the SWAP.
struct ResolveJob {
  uint32_t sample_base = 0;   // SAMPLE_BASE: plane 0, row 0, pixel 0
  uint32_t plane_bytes = 0;   // bytes from one sample plane to the next
  uint32_t sample_pitch = 0;  // bytes per row of a sample plane
  uint32_t out_base = 0;      // the back buffer's COLOR_BASE
  uint32_t out_pitch = 0;     // COLOR_STRIDE
  uint32_t width = 0, height = 0;  // pixels, 0..4095 (VIEWPORT)
  AaMode mode = AaMode::Grid2x2;   // Quincunx filters with its weights; every other mode is a box
  uint32_t count = 4;              // samples per pixel of a box filter, 1..16 (the pattern's)
  bool rgb565 = false, dither = false;  // FB_FORMAT.COLOR, FB_FORMAT.DITHER (of the output)
};

struct ResolveResult {
  uint32_t pixels = 0;      // the RESOLVED_PIXELS counter increment
  uint64_t cycles = 0;      // time the implementation took; 0 when untimed
  uint32_t mem_reads = 0;   // 32-bit sample-plane reads; 0 when not modelled
  uint32_t mem_writes = 0;  // 32-bit display-buffer writes; 0 when not modelled
};

// Why a job cannot run: nullptr when it can. The sample planes and the output rows must lie in
// `mem`, addresses be multiples of the sample size, the box count be 1..16, and the output must
// not overlap the sample planes (a resolve in place would depend on the order of reads and
// writes, which is the implementation's, not the contract's).
const char* resolve_job_error(const ResolveJob& j, const VideoMemory& mem);

class ResolveUnit {
 public:
  virtual ~ResolveUnit() = default;
  // Resolves the frame into the output rows. Returns false, and touches nothing, when
  // resolve_job_error() names a reason.
  virtual bool resolve(const ResolveJob& j, VideoMemory& mem, ResolveResult& r) = 0;
};

// The functional core, untimed: a row at a time through planar channels (the loops vectorise).
class ResolveUnitCore final : public ResolveUnit {
 public:
  bool resolve(const ResolveJob& j, VideoMemory& mem, ResolveResult& r) override;
};

// The reference the core is held to (Resolve.CoreMatchesTheReference): pixel by pixel in raster
// order, the filter written as docs/arithmetic.md states it.
class ResolveUnitReference final : public ResolveUnit {
 public:
  bool resolve(const ResolveJob& j, VideoMemory& mem, ResolveResult& r) override;
};

}  // namespace rg1::core
