// HugeTriangles.*Approx, *Rtl: the huge-triangle cases of docs/stability.md (the seeded random
// sequence and the directed cases, tests/common/huge_triangles.h) on the approx and rtl
// fidelities, held to the contract's bound of the golden model, with the image and the work
// counters of the functional chip (the cores are shared, so they must be the same).
//
// A run per case would spend most of its time starting a chip (a SystemC kernel, seven verilated
// units), so every case of a test runs in one chip run: each is configured, uploaded, drawn once
// and finished before the next, and judged as its frame is shown. The random counts are
// RG1_HUGE_TRIANGLES_APPROX and RG1_HUGE_TRIANGLES_RTL (defaults below: a few seconds each;
// scripts/test.sh --sanitize runs fewer; docs/robustness.md has the 10 000-case command).
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/render/render.h"
#include "sim/render/render_approx.h"
#include "sim/render/rtl_units.h"
#include "sim/render/scene_player.h"
#include "sim/scene/loader.h"
#include "tests/common/huge_triangles.h"

using namespace rg1;

namespace {

struct Work {
  uint32_t clip_rejected = 0, samples_written = 0;
};

uint32_t read_counter(driver::Mmio& bus, regs::Counter c) { return bus.read32(regs::counter(c)); }

// Every scene in one run of the approx chip (with every RTL unit when `rtl`); `check` sees each
// case's frame and work counters, in order, on the caller's stack. Returns the frames shown.
size_t run_cases(bool rtl, const std::vector<scene::Scene>& scenes,
                 const std::function<void(size_t, const Image&, const Work&)>& check) {
  render::RenderOptions o;
  o.fidelity = render::Fidelity::Approx;
  o.keep_frames = false;
  o.keep_history = false;
  render::RtlUnitSet units;
  if (rtl) {
    units = render::make_rtl_units({});
    o.timed_units = units.pointers();
    o.rtl_units = units.names;
    o.memory_model = units.memory.get();
  }
  // A case's counters are read once it is finished, after its frame was shown; so the sink
  // judges the case before, whose counters are in by then, and the last one is judged after the run.
  std::vector<Work> work;
  work.reserve(scenes.size());
  std::optional<Image> waiting;
  o.on_frame = [&](int f, const Image& img) {
    if (f > 0) check(static_cast<size_t>(f) - 1, *waiting, work.at(static_cast<size_t>(f) - 1));
    waiting = img;
  };
  const render::RenderResult r =
      render::run_approx(o, rtl ? "huge triangles (rtl)" : "huge triangles", o.memory_bytes,
                         [&](driver::Mmio& bus, const std::function<uint64_t()>&, render::RenderResult&) {
                           driver::Device dev(bus, o.memory_bytes);
                           uint32_t clip0 = read_counter(bus, regs::Counter::TRI_CLIP_REJECTED);
                           uint32_t samples0 = read_counter(bus, regs::Counter::SAMPLES_WRITTEN);
                           for (const scene::Scene& s : scenes) {
                             render::ScenePlayer player(s, dev);
                             player.upload();  // the last case's meshes are done with: finished below
                             player.frame(0);
                             dev.finish();
                             const uint32_t clip = read_counter(bus, regs::Counter::TRI_CLIP_REJECTED);
                             const uint32_t samples = read_counter(bus, regs::Counter::SAMPLES_WRITTEN);
                             work.push_back({clip - clip0, samples - samples0});
                             clip0 = clip;
                             samples0 = samples;
                           }
                         });
  if (r.frame_count > 0 && waiting) check(r.frame_count - 1, *waiting, work.at(r.frame_count - 1));
  return r.frame_count;
}

scene::Scene parse_case(const std::string& text) {
  scene::Scene s = scene::parse_scene(text, "huge.json", "");
  s.state.swap_interval = 0;  // no vblank waits between cases; the image is the same
  return s;
}

struct Tally {
  int cases = 0, drawn = 0, clipped = 0, failed = 0;
  std::string first_failure;
};

// Judges one case: within the bound of the golden, and the functional chip's image and counters.
// Returns what the golden model counted.
golden::Counts judge_case(const std::string& text, const scene::Scene& s, const Image& img, const Work& w, Tally& t,
                const std::string& label) {
  const golden::Result g = golden::render(s, golden::Options{});
  const render::RenderResult f = render::render_scene(s, {});
  const render::Accuracy a = render::judge(img, g, false);
  ++t.cases;
  t.drawn += g.counts.pixels_drawn > 0 ? 1 : 0;
  t.clipped += g.counts.clipped > 0 ? 1 : 0;
  std::string why;
  if (!a.within_bound) why = a.verdict;
  if (!(img == f.frames.back())) why += " the image differs from functional's;";
  if (w.clip_rejected != f.counters.at("tri_clip_rejected") || w.samples_written != f.counters.at("samples_written"))
    why += " clip-rejected " + std::to_string(w.clip_rejected) + ", written " + std::to_string(w.samples_written) +
           " against functional's " + std::to_string(f.counters.at("tri_clip_rejected")) + ", " +
           std::to_string(f.counters.at("samples_written")) + ";";
  if (!why.empty()) {
    if (t.failed == 0) t.first_failure = label + ":" + why + "\n" + text;
    ++t.failed;
  }
  return g.counts;
}

void random_cases(bool rtl, const char* count_env, int default_count) {
  const test::huge::RandomSet set;
  const int count = test::huge::env_int(count_env, default_count);
  const std::vector<std::string> texts = set.cases(count);
  std::vector<scene::Scene> scenes;
  for (const std::string& t : texts) scenes.push_back(parse_case(t));
  Tally t;
  const size_t shown = run_cases(rtl, scenes, [&](size_t i, const Image& img, const Work& w) {
    judge_case(texts[i], scenes[i], img, w, t, "case " + std::to_string(i));
  });
  std::printf("[ HugeTriangles ] %s: %d cases (seed %llu, radii 1e3..1e%d): %d drawn, %d clipped, %d out of bound or unlike functional\n",
              rtl ? "rtl" : "approx", t.cases, static_cast<unsigned long long>(set.seed), set.log10_max, t.drawn,
              t.clipped, t.failed);
  EXPECT_EQ(shown, static_cast<size_t>(count));
  EXPECT_EQ(t.cases, count);
  EXPECT_EQ(t.failed, 0) << t.first_failure;
  EXPECT_GT(t.drawn, count / 4);  // built to be seen (HugeTriangles.RandomFromRandomEyesMatchGolden)
}

void directed_cases(bool rtl) {
  const std::vector<test::huge::Directed> cases = test::huge::directed_cases();
  std::vector<scene::Scene> scenes;
  for (const auto& c : cases) scenes.push_back(parse_case(c.text));
  Tally t;
  const size_t shown = run_cases(rtl, scenes, [&](size_t i, const Image& img, const Work& w) {
    const golden::Counts g = judge_case(cases[i].text, scenes[i], img, w, t, cases[i].name);
    // As on functional (HugeTriangles.TheIssueCaseFromAnObliqueEyeCoversTheScreen): the issue's
    // triangle is never clip-rejected; each case is rejected where the golden rejects it (the
    // 1e19-unit one lies past the far plane), and every pixel the golden draws is written.
    EXPECT_EQ(w.clip_rejected, static_cast<uint64_t>(g.clip_rejected)) << cases[i].name;
    if (cases[i].name.rfind("eye ", 0) == 0) {
      EXPECT_EQ(w.clip_rejected, 0u) << cases[i].name;
    }
    EXPECT_EQ(w.samples_written, static_cast<uint64_t>(g.pixels_drawn)) << cases[i].name;
    if (cases[i].covers_screen) {
      EXPECT_EQ(g.pixels_drawn, int64_t{scenes[i].viewport.width} * scenes[i].viewport.height) << cases[i].name;
    }
  });
  EXPECT_EQ(shown, cases.size());
  EXPECT_EQ(t.failed, 0) << t.first_failure;
}

}  // namespace

TEST(HugeTriangles, DirectedCasesMatchGoldenApprox) { directed_cases(false); }
TEST(HugeTriangles, DirectedCasesMatchGoldenRtl) { directed_cases(true); }
TEST(HugeTriangles, RandomFromRandomEyesMatchGoldenApprox) { random_cases(false, "RG1_HUGE_TRIANGLES_APPROX", 2000); }
TEST(HugeTriangles, RandomFromRandomEyesMatchGoldenRtl) { random_cases(true, "RG1_HUGE_TRIANGLES_RTL", 1000); }
