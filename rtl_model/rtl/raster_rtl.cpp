#include "rtl_model/rtl/raster_rtl.h"

#include <stdexcept>
#include <string>

#include "Vrg1_raster.h"
#include "rtl_model/rtl/sim_env.h"
#include "verilated.h"
#include "rtl_model/rtl/verilated_unit.h"

namespace rg1::rtl {

namespace {

constexpr uint32_t kTagMask = 0xFFFF;  // the RTL's TagW = 16

void check_job(const core::RasterJob& j, size_t index) {
  const auto fail = [&](const char* what) {
    throw std::invalid_argument("RasterRtl: job " + std::to_string(index) + ": " + what);
  };
  if (!j.t) fail("no triangle");
  const core::Rect& b = j.t->bbox;
  if (b.x0 < 0 || b.y0 < 0 || b.x0 > RasterRtl::kMaxCoord || b.y0 > RasterRtl::kMaxCoord ||
      b.x1 < 0 || b.y1 < 0 || b.x1 > RasterRtl::kMaxCoord || b.y1 > RasterRtl::kMaxCoord)
    fail("bounding box outside [0, 4095]");
  if (j.ox < 0 || j.ox > 15 || j.oy < 0 || j.oy > 15) fail("sample offset outside 0..15");
  if (j.t->plane_count < 0 || j.t->plane_count > core::kPlaneCount) fail("bad plane count");
  if (j.t->plane_first != 0 && j.t->plane_first != core::kPlaneZ) fail("bad first plane");
  // plane_at divides by it; setup never hands over a triangle without area.
  if (j.t->plane_count > 0 && j.t->area2 <= 0) fail("area2 <= 0");
}

}  // namespace

struct RasterRtl::Impl : VerilatedUnit<Vrg1_raster> {
  explicit Impl(const RasterRtlEnv& e)
      : VerilatedUnit<Vrg1_raster>("raster", [](auto& t) {
          t.in_valid_i = 0;
          t.out_ready_i = 0;
        }), env(e), rng(e.seed) {}

  // Puts the job on the input port; it stays there until its handshake. The plane values at the
  // box origin for this sample offset are setup's (core::plane_at, one rounded division each).
  void offer(const core::RasterJob& j, size_t index) {
    const core::Triangle& t = *j.t;
    top->in_x0_i = static_cast<uint16_t>(t.bbox.x0);
    top->in_y0_i = static_cast<uint16_t>(t.bbox.y0);
    top->in_x1_i = static_cast<uint16_t>(t.bbox.x1);
    top->in_y1_i = static_cast<uint16_t>(t.bbox.y1);
    top->in_ox_i = static_cast<uint8_t>(j.ox);
    top->in_oy_i = static_cast<uint8_t>(j.oy);
    uint8_t bias = 0;
    for (int k = 0; k < 3; ++k) {
      top->in_a_i[k] = static_cast<uint64_t>(t.A[k]);
      top->in_b_i[k] = static_cast<uint64_t>(t.B[k]);
      top->in_c_i[k] = static_cast<uint64_t>(t.C[k]);
      if (t.bias[k]) bias = static_cast<uint8_t>(bias | (1u << k));
    }
    top->in_bias_i = bias;
    for (int p = 0; p < core::kPlaneCount; ++p) {
      // A flat triangle's colour (setup_triangle() builds no plane for it) is a constant plane.
      const bool used = p < t.plane_count, built = used && p >= t.plane_first;
      top->in_origin_i[p] = built  ? static_cast<uint64_t>(core::plane_at(t, p, t.bbox.x0, t.bbox.y0, j.ox, j.oy))
                            : used ? static_cast<uint64_t>(t.flat_rgb[p])
                                   : 0;
      top->in_dx_i[p] = built ? static_cast<uint64_t>(t.plane[p].dx) : 0;
      top->in_dy_i[p] = built ? static_cast<uint64_t>(t.plane[p].dy) : 0;
    }
    top->in_tag_i = static_cast<uint16_t>(index & kTagMask);
  }

  RasterRtlStats run(const core::RasterJob* jobs, size_t n, std::vector<core::RasterSpan>& spans,
                     std::vector<RasterSample>* samples) {
    for (size_t i = 0; i < n; ++i) check_job(jobs[i], i);
    current();
    RasterRtlStats st;
    const uint64_t start = cycle;
    size_t next_in = 0;
    bool offered = false;
    HandshakeWatchdog watchdog(cycle);
    // The span being received, and the job the last sample belonged to.
    bool open = false;
    core::RasterSpan cur;
    int expect_x = 0;
    size_t last_job = 0;

    while (next_in < n || !top->idle_o) {
      if (!offered && next_in < n && !rng.chance(env.in_stall)) {
        offer(jobs[next_in], next_in);
        offered = true;
      }
      top->in_valid_i = offered;
      const bool out_ready = !rng.chance(env.out_stall);
      top->out_ready_i = out_ready;

      top->clk_i = 0;
      top->eval();
      wave.low(cycle);

      bool progress = false;
      if (offered && top->in_ready_o) {
        ++next_in;
        offered = false;
        progress = true;
      }
      if (top->out_valid_o && out_ready) {
        progress = true;
        const int x = top->out_x_o, y = top->out_y_o;
        // Jobs leave in order and at most two are in flight, so the 16-bit tag names the job.
        const size_t job = last_job + ((top->out_tag_o - last_job) & kTagMask);
        if (job >= next_in) throw std::runtime_error("RasterRtl: sample of a job not yet given");
        if (top->out_first_o) {
          if (open) throw std::runtime_error("RasterRtl: span started inside a span");
          open = true;
          cur.job = static_cast<uint32_t>(job);
          cur.span.y = y;
          cur.span.x0 = x;
          for (int p = 0; p < core::kPlaneCount; ++p)
            cur.span.start[p] = static_cast<int64_t>(top->out_plane_o[p]);
          expect_x = x;
        } else if (!open || x != expect_x || y != cur.span.y || job != cur.job) {
          throw std::runtime_error("RasterRtl: sample out of span order");
        }
        last_job = job;
        if (samples) {
          RasterSample s;
          s.x = x;
          s.y = y;
          s.job = static_cast<uint32_t>(job);
          s.first = top->out_first_o;
          s.last = top->out_last_o;
          for (int p = 0; p < core::kPlaneCount; ++p)
            s.plane[p] = static_cast<int64_t>(top->out_plane_o[p]);
          samples->push_back(s);
        }
        if (st.samples == 0) st.first_sample = cycle - start;
        ++expect_x;
        ++st.samples;
        if (top->out_last_o) {
          cur.span.x1 = x + 1;
          spans.push_back(cur);
          open = false;
          ++st.spans;
        }
      }

      top->clk_i = 1;
      top->eval();
      wave.high(cycle);
      ++cycle;
      watchdog.cycle_done(progress, cycle, "RasterRtl", "environment never ready?");
    }
    if (open) throw std::runtime_error("RasterRtl: idle inside a span");
    st.cycles = cycle - start;
    return st;
  }

  RasterRtlEnv env;
  StallRng rng;
  uint64_t cycle = 0;
};

RasterRtl::RasterRtl(const RasterRtlEnv& env) : impl_(std::make_unique<Impl>(env)) {}
RasterRtl::~RasterRtl() = default;

void RasterRtl::set_env(const RasterRtlEnv& env) {
  impl_->env = env;
  impl_->rng = StallRng(env.seed);
}
const RasterRtlEnv& RasterRtl::env() const { return impl_->env; }
uint64_t RasterRtl::cycles() const { return impl_->cycle; }

RasterRtlStats RasterRtl::run(const core::RasterJob* jobs, size_t n,
                              std::vector<core::RasterSpan>& spans,
                              std::vector<RasterSample>* samples) {
  return impl_->run(jobs, n, spans, samples);
}

void RasterRtl::walk(const core::RasterJob* jobs, size_t n, std::vector<core::RasterSpan>& out,
                     core::RasterResult& r) {
  r = core::RasterResult{};
  r.cycles = impl_->run(jobs, n, out, nullptr).cycles;
}

void RasterRtl::trace_to(const std::string& path) {
  impl_->current();
  impl_->wave.open(impl_->ctx, *impl_->top, path);
}

}  // namespace rg1::rtl
