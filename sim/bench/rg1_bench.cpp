// rg1_bench: the functional chip (driver + cores) against Mesa's llvmpipe on the same scene, and
// micro-benchmarks of the chip's cores on the very work one frame of that scene gives them.
// What each benchmark measures and how to read it: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "platform/functional_board.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/core/clip.h"
#include "rtl_model/core/pixel_pipe.h"
#include "rtl_model/core/raster.h"
#include "rtl_model/core/setup.h"
#include "rtl_model/core/tnl.h"
#include "sim/bench/gl_reference.h"
#include "sim/bench/prototypes.h"
#include "sim/compare/metrics.h"
#include "sim/compare/png_io.h"
#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/render/render.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"

namespace rg1::bench {
namespace {

using Clock = std::chrono::steady_clock;

// CPU time of every thread of the process: llvmpipe rasterizes on its own thread, so the
// calling thread's CPU time would miss nearly all of its work.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Options {
  std::string scene = RG1_SOURCE_DIR "/scenes/demo.json";
  std::string gl_png, chip_png;
  int lp_threads = 1;
  std::string gl_driver = "llvmpipe";  // or softpipe: GALLIUM_DRIVER of the OSMesa reference
  bool gl = true;  // false: the chip alone, e.g. under callgrind, where llvmpipe's JIT crawls
};

// Video memory of every chip the benchmark builds (--memory-mib): the default board's 4 MiB, more
// for the scaling runs' large targets and meshes.
uint32_t g_memory_bytes = 4u << 20;

// What the chip is asked to draw: the state decoded at a CMD_DRAW and the mesh it names, taken
// from the chip's own registers so the micro-benchmarks see exactly the frame's work.
struct DrawCapture {
  chip::DrawState ds;
  std::vector<core::VertexIn> vertices;
  std::vector<uint32_t> indices;
};

// The functional chip as the driver's bus. With `draws` set it records every draw on its way
// in, and the depth planes as they are when the first draw starts (just cleared).
class BenchBus final : public driver::Mmio {
 public:
  explicit BenchBus(chip::FunctionalChip& c) : chip_(c), inner_(c) {}
  driver::BusResult write(uint32_t addr, uint32_t data) override {
    if (draws && addr == regs::CMD_DRAW) record(regs::cmd_draw::COUNT.get(data));
    return inner_.write(addr, data);
  }
  driver::BusResult read(uint32_t addr, uint32_t& data) override { return inner_.read(addr, data); }
  bool wait_interrupt(uint64_t timeout_ps) override { return inner_.wait_interrupt(timeout_ps); }
  std::vector<DrawCapture>* draws = nullptr;
  std::vector<uint8_t> cleared_depth;

 private:
  void record(uint32_t count) {
    const chip::CommandProcessor& cp = chip_.processor();
    DrawCapture d;
    d.ds = cp.decode_draw_state();
    const core::VideoMemory& mem = cp.memory();
    const bool u32 = regs::ib_format::WIDTH.get(cp.reg(regs::IB_FORMAT)) == static_cast<uint32_t>(regs::ib_format::Width::U32);
    const uint32_t ib = cp.reg(regs::IB_BASE), vb = cp.reg(regs::VB_BASE), stride = cp.reg(regs::VB_STRIDE);
    uint32_t vcount = 0;
    for (uint32_t i = 0; i < count; ++i) {
      uint32_t index = 0;
      if (u32) {
        mem.read32(ib + 4 * i, index);
      } else {
        uint16_t i16 = 0;
        mem.read16(ib + 2 * i, i16);
        index = i16;
      }
      d.indices.push_back(index);
      vcount = std::max(vcount, index + 1);
    }
    for (uint32_t v = 0; v < vcount && mem.contains(vb + v * stride, 24); ++v) {
      float f[6];
      std::memcpy(f, mem.raw(vb + v * stride), sizeof f);
      d.vertices.push_back({{f[0], f[1], f[2]}, {f[3], f[4], f[5]}});
    }
    if (draws->empty()) {
      const uint32_t bytes = d.ds.depth_plane_bytes * static_cast<uint32_t>(d.ds.pattern.count);
      const uint8_t* z = mem.raw(d.ds.pixel.depth_base);
      cleared_depth.assign(z, z + bytes);
    }
    draws->push_back(std::move(d));
  }
  chip::FunctionalChip& chip_;
  platform::FunctionalMmio inner_;
};

// Driver and chip with the meshes uploaded, ready to draw frames.
struct ChipRig {
  chip::FunctionalChip chip;
  BenchBus bus{chip};
  driver::Device dev{bus, g_memory_bytes};
  render::ScenePlayer player;
  explicit ChipRig(const scene::Scene& s) : chip({g_memory_bytes, 0}), player(s, dev) { player.upload(); }
  // Frames until every colour buffer (up to triple buffering) has been drawn once, so that the
  // timed frames do not pay for first touches of fresh video memory.
  void warm_up() {
    for (int i = 0; i < 3; ++i) player.frame(0);
  }
  // The chip's counters are 32 bits wide: differences are taken modulo 2^32, which stays right
  // across a wrap as long as one measurement adds less than 2^32.
  uint32_t samples_written() { return counter(regs::Counter::SAMPLES_WRITTEN); }
  uint32_t counter(regs::Counter c) { return chip.processor().counters().get(c); }
};

const scene::Scene* g_scene = nullptr;
GlReference* g_gl = nullptr;
double g_chip_samples_per_frame = 0;  // the chip's SAMPLES_WRITTEN for one frame (frame 0)
double g_gl_samples_per_frame = 0;    // llvmpipe's GL_SAMPLES_PASSED for frame 0
// The GL reference's Gallium driver (--gl-driver): it names the GL benchmarks and their counters.
std::string g_gl_name = "llvmpipe";

int frame_of(int64_t i) { return static_cast<int>(i % g_scene->frames); }

// Frames after the meshes are in video memory: scene player (driver calls, register writes)
// plus every core of the chip.
void chip_frame(benchmark::State& st) {
  ChipRig rig(*g_scene);
  rig.warm_up();
  using regs::Counter;
  const Counter shown[] = {Counter::SAMPLES_WRITTEN, Counter::VERTICES_SHADED, Counter::TRI_RASTERIZED, Counter::SPANS};
  uint32_t before[4];
  for (int i = 0; i < 4; ++i) before[i] = rig.counter(shown[i]);
  int64_t f = 0;
  for (auto _ : st) rig.player.frame(frame_of(f++));
  const double samples = static_cast<double>(static_cast<uint32_t>(rig.samples_written() - before[0]));
  st.counters["pixels_per_s"] = benchmark::Counter(samples, benchmark::Counter::kIsRate);
  // The work behind one frame, to scale the core micro-benchmarks' time per item by.
  const char* names[] = {"samples_per_frame", "vertices_shaded", "triangles_rasterized", "spans"};
  for (int i = 0; i < 4; ++i)
    st.counters[names[i]] = benchmark::Counter(static_cast<double>(static_cast<uint32_t>(rig.counter(shown[i]) - before[i])),
                                               benchmark::Counter::kAvgIterations);
}

// All of render_scene: a new chip (4 MiB of video memory zeroed), mesh upload over the bus,
// every frame of the scene and its capture from scanout.
// The whole render_scene in one fidelity, with swap interval 0 so that vsync idling does not
// count: frame time, pixels/s and, for the timed fidelities, the real-time factor (simulated
// chip time over wall time).
void chip_render_scene(benchmark::State& st, render::Fidelity f) {
  render::RenderOptions o;
  o.fidelity = f;
  o.memory_bytes = g_memory_bytes;
  o.swap_interval = 0;
  double wall = 0, samples = 0, chip_s = 0, cycles = 0, approx_wall = 0;
  for (auto _ : st) {
    const render::RenderResult r = render::render_scene(*g_scene, o);
    wall += r.wall_seconds;
    samples += static_cast<double>(r.counters.at("samples_written"));
    if (r.timing) {
      chip_s += r.timing->chip_seconds;
      cycles += static_cast<double>(r.timing->total_cycles);
    }
    if (r.approx_reference) approx_wall += r.approx_reference->wall_seconds;
    benchmark::DoNotOptimize(r.frames.data());
  }
  // rtl: the iteration also runs the scene in approx for the cost models' error, so its time is
  // both runs; wall_seconds and real_time_factor are the rtl run's alone, and approx_faster is
  // its wall over that approx run's, in the same iteration (the ratio rg1 render prints).
  st.counters["wall_seconds"] = benchmark::Counter(wall, benchmark::Counter::kAvgIterations);
  if (approx_wall > 0) st.counters["approx_faster"] = benchmark::Counter(wall / approx_wall);
  st.counters["pixels_per_s"] = benchmark::Counter(samples, benchmark::Counter::kIsRate);
  if (f != render::Fidelity::Functional) {
    st.counters["cycles"] = benchmark::Counter(cycles, benchmark::Counter::kAvgIterations);
    st.counters["chip_ms"] = benchmark::Counter(chip_s * 1e3, benchmark::Counter::kAvgIterations);
    st.counters["real_time_factor"] = benchmark::Counter(wall > 0 ? chip_s / wall : 0);
  }
}

// Frames of the memory benchmarks (--memory-frames): enough that a kept frame (1.2 MB at
// 640x480) would stand out of the allocator's noise many times over.
int g_memory_frames = 60;
// The first frames fill the pools later frames reuse (the golden model's layers, the judge's
// planes, the chip's FIFOs): the slope is taken after them.
constexpr int kMemoryWarmFrames = 5;

// Bytes malloc has handed out and not had back: small blocks and the ones it mapped alone.
double heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks) + static_cast<double>(m.hblkhd);
}

// Least-squares slope of y over its index, from `first` on.
double slope(const std::vector<double>& y, size_t first) {
  const size_t n = y.size() > first ? y.size() - first : 0;
  if (n < 2) return 0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = first; i < y.size(); ++i) {
    const double x = static_cast<double>(i);
    sx += x;
    sy += y[i];
    sxx += x * x;
    sxy += x * y[i];
  }
  const double dn = static_cast<double>(n);
  return (dn * sxy - sx * sy) / (dn * sxx - sx * sx);
}

// Memory over frames of an `rg1 render`-style run: render_scene with the options rg1 render
// sets (only the last frame held, no flip or region history) and its default per-frame job in
// the frame sink (the golden model and the judge), the scene's frames set to --memory-frames.
// The sink samples the heap in use after each frame's job; bytes_per_frame is the slope of those
// samples after the warm-up frames (docs/robustness.md, "Memory over frames").
// With `keep_frames` (the control: RenderResult::frames holds every frame, as rg1 render did
// before) the slope must come out at a frame's bytes, which shows the measure sees growth.
void memory_render_frames(benchmark::State& st, render::Fidelity f, bool keep_frames) {
  scene::Scene s = *g_scene;
  s.frames = g_memory_frames;
  render::RenderOptions o;
  o.fidelity = f;
  o.memory_bytes = g_memory_bytes;
  o.swap_interval = 0;
  o.keep_frames = keep_frames;
  o.keep_history = false;
  std::vector<double> heap;
  o.on_frame = [&](int frame, const Image& img) {
    const golden::Result g = golden::render(s, golden::Options{}, frame);
    const render::Accuracy a = render::judge(img, g, s.state.color_format == scene::ColorFormat::RGB565);
    benchmark::DoNotOptimize(a.within_bound);
    heap.push_back(heap_in_use());
  };
  double per_frame = 0, start = 0, end = 0;
  for (auto _ : st) {
    heap.clear();
    const render::RenderResult r = render::render_scene(s, o);
    benchmark::DoNotOptimize(r.frames.data());
    per_frame += slope(heap, kMemoryWarmFrames);
    start += heap.size() > kMemoryWarmFrames ? heap[kMemoryWarmFrames] : 0;
    end += heap.empty() ? 0 : heap.back();
  }
  st.counters["frames"] = g_memory_frames;
  st.counters["bytes_per_frame"] = benchmark::Counter(per_frame, benchmark::Counter::kAvgIterations);
  st.counters["heap_MiB_after_warm_up"] = benchmark::Counter(start / (1 << 20), benchmark::Counter::kAvgIterations);
  st.counters["heap_MiB_at_end"] = benchmark::Counter(end / (1 << 20), benchmark::Counter::kAvgIterations);
  st.counters["frame_bytes"] = 4.0 * s.viewport.width * s.viewport.height;
}

// The golden model alone, per mode: the yardstick's own cost beside the chip's.
void golden_render(benchmark::State& st, golden::Mode mode, scene::Shading shading, int samples_per_axis) {
  golden::Options o;
  o.mode = mode;
  o.shading = shading;
  o.ideal_samples_per_axis = samples_per_axis;
  double drawn = 0;
  for (auto _ : st) {
    const golden::Result r = golden::render(*g_scene, o);
    drawn += static_cast<double>(r.counts.pixels_drawn);
    benchmark::DoNotOptimize(r.image.rgba.data());
  }
  st.counters["pixels_per_s"] = benchmark::Counter(drawn, benchmark::Counter::kIsRate);
}

// CMD_CLEAR alone (colour and depth, as each frame starts), through driver and chip.
void chip_clear(benchmark::State& st) {
  ChipRig rig(*g_scene);
  rig.player.frame(0);
  const chip::CommandProcessor& cp = rig.chip.processor();
  const uint32_t rgba = cp.reg(regs::CLEAR_COLOR), depth = cp.reg(regs::CLEAR_DEPTH);
  for (auto _ : st) rig.dev.clear(true, true, rgba, depth);
  const chip::DrawState ds = cp.decode_draw_state();
  st.SetBytesProcessed(static_cast<int64_t>(st.iterations()) *
                       (ds.color_plane_bytes + ds.depth_plane_bytes * static_cast<uint32_t>(ds.pattern.count)));
}

void llvmpipe_frame(benchmark::State& st) {
  int64_t f = 0;
  for (auto _ : st) g_gl->frame(frame_of(f++));
  const double frames = static_cast<double>(st.iterations());
  // Pixels/s from the chip's count, so both sides are rated on the same work; llvmpipe's own
  // count (an occlusion query outside the loop) is shown beside it as a check.
  st.counters["pixels_per_s"] = benchmark::Counter(frames * g_chip_samples_per_frame, benchmark::Counter::kIsRate);
  st.counters["gl_samples_per_frame"] = g_gl_samples_per_frame;
  st.counters["lp_threads"] = GlReference::llvmpipe_threads();
}

// One chip frame and one llvmpipe frame per iteration, back to back, so that both see the same
// machine load and their ratio is robust to other builds running alongside.
void chip_vs_llvmpipe(benchmark::State& st) {
  ChipRig rig(*g_scene);
  rig.warm_up();
  g_gl->frame(0);
  double chip_s = 0, gl_s = 0, chip_cpu = 0, gl_cpu = 0;
  int64_t f = 0;
  for (auto _ : st) {
    const int fr = frame_of(f++);
    const double c0 = process_cpu_seconds();
    const auto t0 = Clock::now();
    rig.player.frame(fr);
    const auto t1 = Clock::now();
    const double c1 = process_cpu_seconds();
    g_gl->frame(fr);
    const auto t2 = Clock::now();
    const double c2 = process_cpu_seconds();
    chip_s += std::chrono::duration<double>(t1 - t0).count();
    gl_s += std::chrono::duration<double>(t2 - t1).count();
    chip_cpu += c1 - c0;
    gl_cpu += c2 - c1;
  }
  const double n = static_cast<double>(st.iterations());
  st.counters["chip_ms"] = 1e3 * chip_s / n;
  st.counters[g_gl_name + "_ms"] = 1e3 * gl_s / n;
  st.counters["ratio"] = gl_s > 0 ? chip_s / gl_s : 0;
  st.counters["chip_cpu_ms"] = 1e3 * chip_cpu / n;
  st.counters[g_gl_name + "_cpu_ms"] = 1e3 * gl_cpu / n;
  st.counters["cpu_ratio"] = gl_cpu > 0 ? chip_cpu / gl_cpu : 0;
  st.counters["chip_Mpix_s"] = chip_s > 0 ? 1e-6 * g_chip_samples_per_frame * n / chip_s : 0;
  st.counters[g_gl_name + "_Mpix_s"] = gl_s > 0 ? 1e-6 * g_chip_samples_per_frame * n / gl_s : 0;
}

// ---- Micro-benchmarks of the cores, on one frame's work --------------------------------------

struct FrameWork {
  std::vector<DrawCapture> draws;
  std::vector<uint8_t> cleared_depth;
  // Derived stage by stage, each the input of the next micro-benchmark.
  struct Tri {
    size_t draw;
    core::ClipVertex v[3];
    const float* flat() const { return &v[0].a[core::kR]; }  // the provoking vertex's colour
  };
  std::vector<Tri> setup_in;  // after T&L and clipping, fanned
  struct SetTri {
    size_t draw;
    core::Triangle t;
  };
  std::vector<SetTri> raster_in;  // set up, not culled
  struct SpanJob {
    size_t tri;
    core::Span span;
  };
  std::vector<SpanJob> spans;
  uint64_t vertices = 0, triangles_in = 0, pixels = 0;
};

FrameWork* g_work = nullptr;
std::string g_span_error;  // why the prototype cannot be timed, or empty

FrameWork build_frame_work(const scene::Scene& s) {
  FrameWork w;
  ChipRig rig(s);
  rig.bus.draws = &w.draws;
  rig.player.frame(0);
  rig.bus.draws = nullptr;
  w.cleared_depth = rig.bus.cleared_depth;
  for (size_t d = 0; d < w.draws.size(); ++d) {
    const DrawCapture& dc = w.draws[d];
    std::vector<core::ClipVertex> shaded;
    for (const core::VertexIn& v : dc.vertices) shaded.push_back(core::transform_and_light(dc.ds.tnl, v));
    w.vertices += dc.vertices.size();
    const core::Clipper clipper(dc.ds.setup.width, dc.ds.setup.height);
    for (size_t i = 0; i + 3 <= dc.indices.size(); i += 3) {
      ++w.triangles_in;
      core::ClipPolygon poly;
      const core::ClipVertex& a = shaded[dc.indices[i]];
      const core::ClipOutcome o = clipper.clip(a, shaded[dc.indices[i + 1]], shaded[dc.indices[i + 2]], poly);
      if (o == core::ClipOutcome::Rejected || o == core::ClipOutcome::NonFinite) continue;
      for (int k = 1; k + 1 < poly.count; ++k) {
        w.setup_in.push_back({d, {poly.v[0], poly.v[k], poly.v[k + 1]}});
      }
    }
  }
  for (const FrameWork::Tri& t : w.setup_in) {
    FrameWork::SetTri st{t.draw, {}};
    if (core::setup_triangle(w.draws[t.draw].ds.setup, t.v[0], t.v[1], t.v[2], t.flat(), st.t) == core::SetupOutcome::Ok)
      w.raster_in.push_back(st);
  }
  for (size_t i = 0; i < w.raster_in.size(); ++i) {
    const chip::DrawState& ds = w.draws[w.raster_in[i].draw].ds;
    core::SpanWalker walker(w.raster_in[i].t, ds.pattern.s[0].x, ds.pattern.s[0].y);
    FrameWork::SpanJob job{i, {}};
    while (walker.next(job.span)) {
      w.spans.push_back(job);
      w.pixels += static_cast<uint64_t>(job.span.x1 - job.span.x0);
    }
  }
  return w;
}

// items/s from Google Benchmark, and the same as time per item, which is what a hot-spot
// estimate multiplies by the frame's item count.
void per_item(benchmark::State& st, uint64_t items_per_iteration, const char* item, const char* items) {
  const double n = static_cast<double>(items_per_iteration) * static_cast<double>(st.iterations());
  st.SetItemsProcessed(static_cast<int64_t>(n));
  st.counters[std::string("time_per_") + item] =
      benchmark::Counter(n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters[std::string(items) + "_per_frame"] = static_cast<double>(items_per_iteration);
}

void core_tnl(benchmark::State& st) {
  const FrameWork& w = *g_work;
  for (auto _ : st) {
    for (const DrawCapture& d : w.draws) {
      const core::TnlLighting lit = core::prepare_lighting(d.ds.tnl);  // once per draw, as the chip does
      for (const core::VertexIn& v : d.vertices) {
        core::ClipVertex out = core::transform_and_light(d.ds.tnl, lit, v);
        benchmark::DoNotOptimize(out);
      }
    }
  }
  per_item(st, w.vertices, "vertex", "vertices");
}

void core_clip(benchmark::State& st) {
  const FrameWork& w = *g_work;
  // The clipper's input: every triangle of the frame after T&L, rebuilt from the captures.
  std::vector<std::vector<core::ClipVertex>> shaded(w.draws.size());
  for (size_t d = 0; d < w.draws.size(); ++d)
    for (const core::VertexIn& v : w.draws[d].vertices) shaded[d].push_back(core::transform_and_light(w.draws[d].ds.tnl, v));
  for (auto _ : st) {
    for (size_t d = 0; d < w.draws.size(); ++d) {
      const core::Clipper clipper(w.draws[d].ds.setup.width, w.draws[d].ds.setup.height);
      const std::vector<uint32_t>& ix = w.draws[d].indices;
      for (size_t i = 0; i + 3 <= ix.size(); i += 3) {
        core::ClipPolygon poly;
        benchmark::DoNotOptimize(clipper.clip(shaded[d][ix[i]], shaded[d][ix[i + 1]], shaded[d][ix[i + 2]], poly));
      }
    }
  }
  per_item(st, w.triangles_in, "triangle", "triangles");
}

void core_setup(benchmark::State& st) {
  const FrameWork& w = *g_work;
  core::Triangle t;
  for (auto _ : st) {
    for (const FrameWork::Tri& tri : w.setup_in) {
      benchmark::DoNotOptimize(core::setup_triangle(w.draws[tri.draw].ds.setup, tri.v[0], tri.v[1], tri.v[2], tri.flat(), t));
      benchmark::ClobberMemory();
    }
  }
  per_item(st, w.setup_in.size(), "triangle", "triangles");
  st.counters["rasterized_per_frame"] = static_cast<double>(w.raster_in.size());
}

void core_span_walker(benchmark::State& st) {
  const FrameWork& w = *g_work;
  for (auto _ : st) {
    for (const FrameWork::SetTri& t : w.raster_in) {
      const chip::DrawState& ds = w.draws[t.draw].ds;
      core::SpanWalker walker(t.t, ds.pattern.s[0].x, ds.pattern.s[0].y);
      core::Span span;
      while (walker.next(span)) benchmark::DoNotOptimize(span);
    }
  }
  per_item(st, w.pixels, "pixel", "pixels");
  st.counters["spans_per_frame"] = static_cast<double>(w.spans.size());
}

using ShadeSpanFn = bool (*)(const core::Span&, const core::Triangle&, const core::PixelState&, core::VideoMemory&,
                             core::Counters&);

// One frame's spans through a shade_span implementation, with the depth buffer reset to its
// cleared state before each pass (not timed), so every pass passes and fails as the frame did.
void time_shade_span(benchmark::State& st, ShadeSpanFn fn) {
  const FrameWork& w = *g_work;
  core::VideoMemory mem(g_memory_bytes);
  core::Counters cnt;
  const core::PixelState& p0 = w.draws.front().ds.pixel;
  for (auto _ : st) {
    st.PauseTiming();
    std::memcpy(mem.raw(p0.depth_base), w.cleared_depth.data(), w.cleared_depth.size());
    st.ResumeTiming();
    for (const FrameWork::SpanJob& j : w.spans) {
      const FrameWork::SetTri& t = w.raster_in[j.tri];
      benchmark::DoNotOptimize(fn(j.span, t.t, w.draws[t.draw].ds.pixel, mem, cnt));
    }
  }
  per_item(st, w.pixels, "pixel", "pixels");
}

void core_shade_span(benchmark::State& st) {
  if (g_work->draws.empty()) {
    st.SkipWithError("the scene draws nothing");
    return;
  }
  time_shade_span(st, &core::shade_span);
}

// The generic path the fused loops replace (and are tested against), on the same spans.
void core_shade_span_reference(benchmark::State& st) {
  if (g_work->draws.empty()) {
    st.SkipWithError("the scene draws nothing");
    return;
  }
  time_shade_span(st, &core::shade_span_reference);
}

// ---- The proposed replacement (prototypes.h), on the same work -----------------------------

void proto_shade_span(benchmark::State& st) {
  if (!g_span_error.empty()) {
    st.SkipWithError(g_span_error.c_str());
    return;
  }
  time_shade_span(st, &proto::shade_span);
}

// The prototype must leave exactly what the chip leaves; a benchmark of a wrong answer would be
// worthless. Returns an empty string or what differs.
std::string check_shade_span(const FrameWork& w) {
  if (w.draws.empty()) return "the scene draws nothing";
  core::VideoMemory a(g_memory_bytes), b(g_memory_bytes);
  core::Counters ca, cb;
  const core::PixelState& p0 = w.draws.front().ds.pixel;
  std::memcpy(a.raw(p0.depth_base), w.cleared_depth.data(), w.cleared_depth.size());
  std::memcpy(b.raw(p0.depth_base), w.cleared_depth.data(), w.cleared_depth.size());
  for (const FrameWork::SpanJob& j : w.spans) {
    const FrameWork::SetTri& t = w.raster_in[j.tri];
    const core::PixelState& ps = w.draws[t.draw].ds.pixel;
    if (core::shade_span(j.span, t.t, ps, a, ca) != proto::shade_span(j.span, t.t, ps, b, cb))
      return "proto::shade_span refuses a span the core takes, or the reverse";
  }
  if (std::memcmp(a.raw(0), b.raw(0), a.size()) != 0) return "proto::shade_span writes other bytes than core::shade_span";
  if (ca.v != cb.v) return "proto::shade_span counts differently from core::shade_span";
  return "";
}

// ---- Setup ------------------------------------------------------------------------------------

bool take(const char* arg, const char* name, std::string& out) {
  const size_t n = std::strlen(name);
  if (std::strncmp(arg, name, n) != 0 || arg[n] != '=') return false;
  out = arg + n + 1;
  return true;
}

int run(int argc, char** argv) {
  // Google Benchmark answers --help itself and exits, so ours has to come first.
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf("rg1_bench [--scene=FILE] [--gl-png=PNG] [--chip-png=PNG] [--lp-threads=N] [--gl-driver=NAME] [--no-gl] [benchmark flags]\n"
                  "  --scene       scene to render (default scenes/demo.json)\n"
                  "  --gl-png      write llvmpipe's frame 0 as PNG\n"
                  "  --chip-png    write the chip's frame 0 (render_scene, functional) as PNG\n"
                  "  --lp-threads  LP_NUM_THREADS for llvmpipe (default 1; 0 draws on the calling thread)\n"
                  "  --gl-driver   llvmpipe (default) or softpipe: the GL reference's Gallium driver\n"
                  "  --no-gl       chip benchmarks only, no OSMesa context (for profiling)\n"
                  "  --memory-mib  video memory of the chips in MiB (default 4)\n"
                  "  --memory-frames  frames of the memory/render_frames runs (default 60)\n"
                  "Google Benchmark's flags (docs/benchmarks.md):\n");
      std::fflush(stdout);
      break;
    }
  }
  // The per-core benchmarks need one frame's work captured stage by stage, which for a scene of
  // a million triangles is hundreds of MB: captured only when the filter can select them.
  std::string filter;
  for (int i = 1; i < argc; ++i) take(argv[i], "--benchmark_filter", filter);
  benchmark::Initialize(&argc, argv);
  Options opt;
  for (int i = 1; i < argc; ++i) {
    std::string v;
    if (take(argv[i], "--scene", v)) {
      opt.scene = v;
    } else if (take(argv[i], "--gl-png", v)) {
      opt.gl_png = v;
    } else if (take(argv[i], "--chip-png", v)) {
      opt.chip_png = v;
    } else if (take(argv[i], "--gl-driver", v)) {
      if (v != "llvmpipe" && v != "softpipe") {
        std::fprintf(stderr, "rg1_bench: --gl-driver takes llvmpipe or softpipe, not '%s'\n", v.c_str());
        return 2;
      }
      opt.gl_driver = v;
    } else if (take(argv[i], "--lp-threads", v)) {
      opt.lp_threads = std::stoi(v);
    } else if (take(argv[i], "--memory-mib", v)) {
      const int mib = std::stoi(v);
      if (mib < 1 || mib > 16) {  // the chip's aperture
        std::fprintf(stderr, "rg1_bench: --memory-mib takes 1..16, not '%s'\n", v.c_str());
        return 2;
      }
      g_memory_bytes = static_cast<uint32_t>(mib) << 20;
    } else if (take(argv[i], "--memory-frames", v)) {
      g_memory_frames = std::stoi(v);
      if (g_memory_frames < kMemoryWarmFrames + 2) {
        std::fprintf(stderr, "rg1_bench: --memory-frames takes at least %d (the warm-up and two more)\n", kMemoryWarmFrames + 2);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--no-gl") == 0) {
      opt.gl = false;
    } else {
      std::fprintf(stderr, "rg1_bench: unknown argument '%s' (--help lists them)\n", argv[i]);
      return 2;
    }
  }
  if (!opt.gl && !opt.gl_png.empty()) {
    std::fprintf(stderr, "rg1_bench: --gl-png needs the GL reference, which --no-gl turns off\n");
    return 2;
  }
  const scene::Scene s = scene::load_scene(opt.scene);
  g_scene = &s;

  std::unique_ptr<GlReference> gl;
  if (opt.gl) {
    g_gl_name = opt.gl_driver;
    gl = std::make_unique<GlReference>(s, opt.lp_threads, opt.gl_driver);
    gl->upload();
    gl->frame(0);  // llvmpipe compiles its shaders on the first draw: keep that out of the timings
    g_gl = gl.get();
    g_gl_samples_per_frame = static_cast<double>(gl->samples_passed(0));
    gl->frame(0);
    if (!opt.gl_png.empty()) write_png(opt.gl_png, gl->image());
  }
  {
    ChipRig rig(s);
    rig.player.frame(0);
    g_chip_samples_per_frame = static_cast<double>(rig.samples_written());
  }
  render::RenderOptions image_options;
  image_options.memory_bytes = g_memory_bytes;
  const render::RenderResult chip_image = render::render_scene(s, image_options);
  if (!opt.chip_png.empty()) write_png(opt.chip_png, chip_image.frames.front());
  bool need_work = filter.empty() || filter == "all" || filter[0] == '-';
  if (!need_work) {
    const std::regex re(filter);
    for (const char* name : {"core/tnl", "core/clip", "core/setup", "core/span_walker", "core/shade_span",
                             "core/shade_span_reference", "proto/shade_span"})
      need_work = need_work || std::regex_search(name, re);
  }
  FrameWork work = need_work ? build_frame_work(s) : FrameWork{};
  g_work = &work;
  // A prototype that no longer matches the chip (the chip changed under it) is skipped with the
  // reason rather than failing the run: it is evidence for a proposal, not part of the chip.
  g_span_error = need_work ? check_shade_span(work) : "not captured (--benchmark_filter)";

  benchmark::AddCustomContext("scene", opt.scene);
  benchmark::AddCustomContext("chip_samples_per_frame", std::to_string(static_cast<uint64_t>(g_chip_samples_per_frame)));
  if (gl) {
    benchmark::AddCustomContext("gl_renderer", gl->renderer());
    benchmark::AddCustomContext("llvmpipe_threads", std::to_string(GlReference::llvmpipe_threads()));
    benchmark::AddCustomContext("LP_NUM_THREADS", std::to_string(opt.lp_threads));
    benchmark::AddCustomContext("gl_samples_per_frame", std::to_string(static_cast<uint64_t>(g_gl_samples_per_frame)));
    // Shows in every run that both sides drew the same picture (rg1 compare gives the detail).
    const Comparison cmp = compare(chip_image.frames.front(), gl->image());
    char psnr[64];
    std::snprintf(psnr, sizeof psnr, "%.2f dB, %lld pixels differ", cmp.psnr_db, static_cast<long long>(cmp.differing_pixels));
    benchmark::AddCustomContext("chip_vs_" + g_gl_name + "_frame0", psnr);
    if (gl->renderer().find(g_gl_name) == std::string::npos) {
      std::fprintf(stderr, "rg1_bench: OSMesa runs on '%s', not %s: the comparison would be meaningless\n",
                   gl->renderer().c_str(), g_gl_name.c_str());
      return 1;
    }
  }

  benchmark::RegisterBenchmark("chip/frame", chip_frame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
  benchmark::RegisterBenchmark("chip/render_scene", chip_render_scene, render::Fidelity::Functional)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
  benchmark::RegisterBenchmark("approx/render_scene", chip_render_scene, render::Fidelity::Approx)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
  benchmark::RegisterBenchmark("rtl/render_scene", chip_render_scene, render::Fidelity::Rtl)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
  for (const auto f : {render::Fidelity::Functional, render::Fidelity::Approx, render::Fidelity::Rtl})
    benchmark::RegisterBenchmark((std::string("memory/render_frames/") + render::fidelity_name(f)).c_str(), memory_render_frames, f, false)
        ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
  benchmark::RegisterBenchmark("memory/render_frames_kept/functional", memory_render_frames, render::Fidelity::Functional, true)
      ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
  benchmark::RegisterBenchmark("golden/spec_gouraud", golden_render, golden::Mode::Spec, scene::Shading::Gouraud, 1)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("golden/spec_phong", golden_render, golden::Mode::Spec, scene::Shading::Phong, 1)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("golden/ideal_phong_8x8", golden_render, golden::Mode::Ideal, scene::Shading::Phong, 8)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
  benchmark::RegisterBenchmark("chip/clear", chip_clear)->Unit(benchmark::kMicrosecond);
  if (gl) {
    benchmark::RegisterBenchmark((g_gl_name + "/frame").c_str(), llvmpipe_frame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
    benchmark::RegisterBenchmark(("ratio/chip_vs_" + g_gl_name).c_str(), chip_vs_llvmpipe)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
  }
  benchmark::RegisterBenchmark("core/tnl", core_tnl)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("core/clip", core_clip)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("core/setup", core_setup)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("core/span_walker", core_span_walker)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("core/shade_span", core_shade_span)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("core/shade_span_reference", core_shade_span_reference)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("proto/shade_span", proto_shade_span)->Unit(benchmark::kMicrosecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  g_gl = nullptr;  // before `gl` goes
  return 0;
}

}  // namespace
}  // namespace rg1::bench

int main(int argc, char** argv) {
  try {
    return rg1::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rg1_bench: %s\n", e.what());
    return 1;
  }
}
