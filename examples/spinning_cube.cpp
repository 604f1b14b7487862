// A spinning lit cube on the functional chip (no time: each swap consumes its vblank at once).
//   spinning_cube [FRAMES] [OUT.ppm]
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "cube.h"
#include "platform/functional_board.h"

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 30;
  const char* out = argc > 2 ? argv[2] : "cube_functional.ppm";
  try {
    rg1::platform::FunctionalBoard board;
    board.run([&](rg1::driver::Mmio& bus) { example::spin_cube(bus, board.memory_bytes(), frames, out); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spinning_cube: %s\n", e.what());
    return 1;
  }
  return 0;
}
