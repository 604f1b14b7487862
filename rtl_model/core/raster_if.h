// The interpolator's scan conversion as a swappable part: triangles at sample offsets in, spans
// out in SpanWalker's order. The C++ walker (RasterCore, below) and the verilated RTL
// (rtl::RasterRtl, rtl_model/rtl/raster_rtl.h) both implement it, so the command processor or a
// SystemC shell can take either (docs/rtl.md, "Swapping").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rtl_model/core/raster.h"

namespace rg1::core {

// One walk: a set-up triangle at one sample offset (ox, oy) in 1/16 px.
struct RasterJob {
  const Triangle* t = nullptr;
  int ox = 8, oy = 8;
};

// A span and the job it belongs to.
struct RasterSpan {
  Span span;
  uint32_t job = 0;  // index into the jobs passed to walk()
};

struct RasterResult {
  uint64_t cycles = 0;  // time the implementation took; 0 when untimed
};

class Rasterizer {
 public:
  virtual ~Rasterizer() = default;
  // Appends the spans of every job to `out`, job by job, each job's rows top to bottom: the
  // order n SpanWalkers run one after the other would give. Only the first plane_count entries
  // of Span::start are defined.
  virtual void walk(const RasterJob* jobs, size_t n, std::vector<RasterSpan>& out,
                    RasterResult& r) = 0;
};

// The functional core: SpanWalker, untimed.
class RasterCore final : public Rasterizer {
 public:
  void walk(const RasterJob* jobs, size_t n, std::vector<RasterSpan>& out,
            RasterResult& r) override {
    r = RasterResult{};
    for (size_t j = 0; j < n; ++j) {
      SpanWalker w(*jobs[j].t, jobs[j].ox, jobs[j].oy);
      RasterSpan s;
      s.job = static_cast<uint32_t>(j);
      while (w.next(s.span)) out.push_back(s);
    }
  }
};

}  // namespace rg1::core
