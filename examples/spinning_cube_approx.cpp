// The same program on the cycle-approximate chip: the host runs in a SystemC thread over the
// PCI-like bus, swaps wait for real vblanks at 60 Hz, and the run leaves a Perfetto trace.
//   spinning_cube_approx [FRAMES] [OUT.ppm] [TRACE.json]
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "cube.h"
#include "platform/approx_board.h"

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 30;
  const char* out = argc > 2 ? argv[2] : "cube_approx.ppm";
  rg1::platform::ApproxBoardConfig cfg;
  cfg.trace_path = argc > 3 ? argv[3] : "cube_approx_trace.json";
  try {
    rg1::platform::ApproxBoard board(cfg);
    board.run([&](rg1::driver::Mmio& bus) { example::spin_cube(bus, board.memory_bytes(), frames, out); });
    std::printf("simulated %.3f ms; trace: %s\n", static_cast<double>(board.end_ps()) * 1e-9, cfg.trace_path.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spinning_cube_approx: %s\n", e.what());
    return 1;
  }
  return 0;
}
