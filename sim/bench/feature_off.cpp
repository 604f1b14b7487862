// rg1_feature_bench: what a feature the scene leaves off still costs the functional chip
// (issue 11, "leave out what the scene does not need"). For each of fog, AA, lighting and
// specular, one scene where the feature would matter, with the feature off in its state, is
// recorded once as bus traffic and replayed, frame for frame, into three chips: the product
// build, which tests the feature's state at run time; a build with the feature compiled out
// (rtl_model/core/features.h); and a second copy of the product built the way the compiled-out
// one is, which shows what code placement alone moves. All are in this one process, timed in
// turn frame by frame so that they see the same machine load, and each figure is the median
// over frames of one build's time over the compiled-out build's, minus 1.
// docs/benchmarks.md gives the figures and how to read them.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "driver/device.h"
#include "platform/functional_board.h"
#include "rtl_model/chip/functional_chip.h"
#include "sim/bench/feature_replay.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"

namespace rg1::bench {
namespace {

using Clock = std::chrono::steady_clock;
using rg1bench::BusOp;
using rg1bench::BusRecording;
using rg1bench::Replayer;

constexpr int kWarmUpFrames = 3;     // every colour buffer drawn once before the timed frames
constexpr int kRecordedFrames = 24;  // replayed in a loop; a fresh chip after the last one

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The functional bus, recording every call into the op list `into` points at.
class RecordingBus final : public driver::Mmio {
 public:
  explicit RecordingBus(chip::FunctionalChip& c) : inner_(c) {}
  driver::BusResult write(uint32_t addr, uint32_t data) override {
    into->push_back({BusOp::kWrite, addr, data});
    return inner_.write(addr, data);
  }
  driver::BusResult read(uint32_t addr, uint32_t& data) override {
    const driver::BusResult r = inner_.read(addr, data);
    into->push_back({BusOp::kRead, addr, data});
    return r;
  }
  bool wait_interrupt(uint64_t timeout_ps) override {
    // The functional bus answers at once whatever the timeout, so only the answer is kept.
    const bool irq = inner_.wait_interrupt(timeout_ps);
    into->push_back({BusOp::kWaitInterrupt, 0, irq ? 1u : 0u});
    return irq;
  }
  std::vector<BusOp>* into = nullptr;

 private:
  platform::FunctionalMmio inner_;
};

BusRecording record(const scene::Scene& s) {
  constexpr uint32_t kMemory = 8u << 20;
  BusRecording rec;
  rec.memory_bytes = kMemory;
  chip::FunctionalChip chip({kMemory});
  RecordingBus bus(chip);
  bus.into = &rec.setup;
  driver::Device dev(bus, kMemory);
  render::ScenePlayer player(s, dev);
  player.upload();
  for (int i = 0; i < kWarmUpFrames; ++i) player.frame(0);
  rec.frames.resize(kRecordedFrames);
  for (int f = 0; f < kRecordedFrames; ++f) {
    bus.into = &rec.frames[static_cast<size_t>(f)];
    player.frame(f % s.frames);
  }
  return rec;
}

struct Case {
  const char* feature;
  const char* scene;                         // under the source tree
  std::function<void(scene::Scene&)> off;    // turns the feature off in the scene's state
  std::unique_ptr<Replayer> (*without)(const BusRecording&);
};

std::vector<Case> cases() {
  return {
      {"fog", "scenes/fog.json", [](scene::Scene& s) { s.fog.mode = scene::FogMode::Off; },
       rg1bench::make_replayer_without_fog},
      {"aa", "scenes/demo.json", [](scene::Scene& s) { s.state.aa = scene::AAMode::None; },
       rg1bench::make_replayer_without_aa},
      {"lighting", "scenes/lights.json", [](scene::Scene& s) { s.state.lighting = false; },
       rg1bench::make_replayer_without_lighting},
      {"specular", "scenes/lights.json",
       [](scene::Scene& s) {
         for (scene::Object& o : s.objects) o.material.specular = glm::dvec3(0.0);
       },
       rg1bench::make_replayer_without_specular},
  };
}

// The work of one case, built once: the recording both chips replay.
struct Prepared {
  BusRecording rec;
  // The product build; a second copy of it built like `without` (rg1 renamed, every feature
  // in), whose speed against the product's is what code placement alone does; and the build
  // without the feature.
  std::unique_ptr<Replayer> product, copy, without;
  std::string error;  // why the case cannot be timed, or empty
};

// In place: the replayers keep a reference to p.rec.
void prepare(const Case& c, Prepared& p) {
  scene::Scene s = scene::load_scene(std::string(RG1_SOURCE_DIR) + "/" + c.scene);
  c.off(s);
  p.rec = record(s);
  p.product = rg1bench::make_replayer_product(p.rec);
  p.copy = rg1bench::make_replayer_product_copy(p.rec);
  p.without = c.without(p.rec);
  // The compiled-out build must draw what the product draws with the feature off, frame for
  // frame, or the comparison would time different work.
  for (size_t f = 0; f < p.rec.frames.size(); ++f) {
    p.product->frame(f);
    p.copy->frame(f);
    p.without->frame(f);
    if (p.product->capture() != p.without->capture() || p.product->capture() != p.copy->capture()) {
      p.error = std::string("the build without ") + c.feature + " draws another image at frame " + std::to_string(f);
      return;
    }
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return 1.0;
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  return v[m];
}

// Google Benchmark calls a benchmark more than once (to size its iterations, per repetition):
// the recording and the check are made at the first call only.
Prepared& prepared(const Case& c) {
  static std::vector<std::pair<const Case*, std::unique_ptr<Prepared>>> done;
  for (auto& [k, v] : done)
    if (k == &c) return *v;
  auto p = std::make_unique<Prepared>();
  try {
    prepare(c, *p);
  } catch (const std::exception& e) {
    p->error = e.what();
  }
  done.emplace_back(&c, std::move(p));
  return *done.back().second;
}

void feature_off(benchmark::State& st, const Case* c) {
  Prepared& p = prepared(*c);
  if (!p.error.empty()) {
    st.SkipWithError(p.error.c_str());
    return;
  }
  Replayer* chips[3] = {p.product.get(), p.copy.get(), p.without.get()};
  for (Replayer* r : chips) r->reset();
  double wall[3] = {0, 0, 0};
  // Per frame, each build against the one without the feature, in thread CPU time: a frame the
  // scheduler preempts or another process evicts spoils one ratio, not the sums, so the medians
  // are the figures to read on a loaded machine.
  std::vector<double> wall_ratio, cpu_ratio, copy_ratio, placement;
  size_t f = 0;
  int64_t n = 0;
  for (auto _ : st) {
    if (f == p.rec.frames.size()) {
      st.PauseTiming();
      for (Replayer* r : chips) r->reset();
      f = 0;
      st.ResumeTiming();
    }
    // Rotate which build goes first, so none always runs on another's warm caches.
    double fw[3], fc[3];
    for (int k = 0; k < 3; ++k) {
      const int which = static_cast<int>((n + k) % 3);
      const double c0 = thread_cpu_seconds();
      const auto t0 = Clock::now();
      chips[which]->frame(f);
      fw[which] = std::chrono::duration<double>(Clock::now() - t0).count();
      fc[which] = thread_cpu_seconds() - c0;
    }
    for (int k = 0; k < 3; ++k) wall[k] += fw[k];
    if (fw[2] > 0) wall_ratio.push_back(fw[0] / fw[2]);
    if (fc[2] > 0) {
      cpu_ratio.push_back(fc[0] / fc[2]);
      copy_ratio.push_back(fc[1] / fc[2]);
    }
    if (fc[1] > 0) placement.push_back(fc[0] / fc[1]);
    ++f;
    ++n;
  }
  const double frames = static_cast<double>(n);
  st.counters["product_ms"] = 1e3 * wall[0] / frames;
  st.counters["copy_ms"] = 1e3 * wall[1] / frames;
  st.counters["compiled_out_ms"] = 1e3 * wall[2] / frames;
  st.counters["overhead_pct"] = 100.0 * (median(wall_ratio) - 1.0);
  st.counters["cpu_overhead_pct"] = 100.0 * (median(cpu_ratio) - 1.0);
  st.counters["copy_cpu_overhead_pct"] = 100.0 * (median(copy_ratio) - 1.0);
  st.counters["placement_pct"] = 100.0 * (median(placement) - 1.0);
}

int run(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc > 1) {
    std::fprintf(stderr, "rg1_feature_bench: unknown argument '%s' (Google Benchmark's flags only)\n", argv[1]);
    return 2;
  }
  static const std::vector<Case> all = cases();
  for (const Case& c : all)
    benchmark::RegisterBenchmark((std::string("feature_off/") + c.feature).c_str(), feature_off, &c)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace
}  // namespace rg1::bench

int main(int argc, char** argv) {
  try {
    return rg1::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rg1_feature_bench: %s\n", e.what());
    return 1;
  }
}
