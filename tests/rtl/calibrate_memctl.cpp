// rg1_memctl_calibrate SCENE... [--window W]...: the approx model's memory charge for each
// scene's pixel and clear traffic against the SDRAM controller RTL playing the same bursts
// (tests/rtl/memctl_calibration.h). Prints, per scene and window, the words moved, the row
// misses and the busy cycles of both, and the cycle error of approx in percent.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "rtl_model/mem/sdram_controller.h"
#include "rtl_model/rtl/memctl_rtl.h"
#include "sim/scene/loader.h"
#include "tests/rtl/memctl_calibration.h"

namespace {

const char* const kPortNames[rg1::mem::kPortCount] = {"scanout", "z_read", "z_write", "color_write",
                                                       "color_read", "vertex", "host"};

double pct(double approx, double rtl) { return rtl == 0 ? 0 : 100.0 * (approx - rtl) / rtl; }

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenes;
  std::vector<uint32_t> windows;
  bool cpp_only = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--window") == 0 && i + 1 < argc) {
      windows.push_back(static_cast<uint32_t>(std::strtoul(argv[++i], nullptr, 10)));
    } else if (std::strcmp(argv[i], "--cpp") == 0) {
      cpp_only = true;
    } else if (argv[i][0] == '-') {
      std::fprintf(stderr, "usage: rg1_memctl_calibrate SCENE... [--window W]... [--cpp]\n");
      return 1;
    } else {
      scenes.emplace_back(argv[i]);
    }
  }
  if (scenes.empty()) {
    std::fprintf(stderr, "usage: rg1_memctl_calibrate SCENE... [--window W]... [--cpp]\n");
    return 1;
  }
  if (windows.empty()) windows = {1, 4, 16};
  try {
    for (const std::string& path : scenes) {
      const rg1::scene::Scene s = rg1::scene::load_scene(path);
      rg1::sc::TimingConfig cfg;
      cfg.memory.span_words = 0;  // the per-batch charge (bytes / 8), then the words per burst
      const rg1::calib::CapturedTraffic t = rg1::calib::capture(s, cfg);
      cfg.memory.span_words = 1;
      const rg1::calib::ApproxCharge sw = rg1::calib::capture(s, cfg).approx;
      std::printf("%s: %zu bursts from %llu spans and %llu clears; approx charges %llu words + %llu misses = %llu cycles"
                  " (%.1f %% of its memory cycles for all clients)\n",
                  path.c_str(), t.bursts.size(), static_cast<unsigned long long>(t.spans),
                  static_cast<unsigned long long>(t.clears), static_cast<unsigned long long>(t.approx.words),
                  static_cast<unsigned long long>(t.approx.misses), static_cast<unsigned long long>(t.approx.cycles),
                  t.approx_all_cycles ? 100.0 * static_cast<double>(t.approx.cycles) / static_cast<double>(t.approx_all_cycles) : 0.0);
      uint64_t words[rg1::mem::kPortCount] = {};
      for (const rg1::mem::Burst& b : t.bursts) words[b.port] += b.words;
      for (int p : {rg1::mem::kPortZRead, rg1::mem::kPortZWrite, rg1::mem::kPortColorWrite})
        std::printf("  %-11s words: approx %llu, RTL %llu (%+.2f %%)\n", kPortNames[p],
                    static_cast<unsigned long long>(t.approx.port_words[p]), static_cast<unsigned long long>(words[p]),
                    pct(static_cast<double>(t.approx.port_words[p]), static_cast<double>(words[p])));
      for (uint32_t w : windows) {
        rg1::mem::SdramController ref;
        rg1::rtl::MemCtlRtl rtl;
        rg1::mem::MemCtlModel& m = cpp_only ? static_cast<rg1::mem::MemCtlModel&>(ref) : rtl;
        const auto t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        const rg1::calib::PlayResult r = rg1::calib::play(m, t.bursts, w, 4u << 20);
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        std::printf("  window %2u: %s busy %llu cycles (%llu words, %llu misses), %llu cycles to drain;"
                    " approx error %+.2f %% (words %+.2f %%, misses %+.2f %%), with span_words %+.2f %%;"
                    " %.2f M cycles/s wall, %.2f M per CPU second (model and driver)\n",
                    w, cpp_only ? "C++" : "RTL", static_cast<unsigned long long>(r.st.busy),
                    static_cast<unsigned long long>(r.words), static_cast<unsigned long long>(r.st.row_misses),
                    static_cast<unsigned long long>(r.st.cycles),
                    pct(static_cast<double>(t.approx.cycles), static_cast<double>(r.st.busy)),
                    pct(static_cast<double>(t.approx.words), static_cast<double>(r.words)),
                    pct(static_cast<double>(t.approx.misses), static_cast<double>(r.st.row_misses)),
                    pct(static_cast<double>(sw.cycles), static_cast<double>(r.st.busy)),
                    static_cast<double>(r.st.cycles) / sec / 1e6, static_cast<double>(r.st.cycles) / cpu / 1e6);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rg1_memctl_calibrate: %s\n", e.what());
    return 1;
  }
  return 0;
}
