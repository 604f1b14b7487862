// libFuzzer: the OBJ reader on any bytes. A malformed file ends in a SceneError at a line and
// column; a file it accepts gives a consistent mesh (an index per corner, a normal per vertex).
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scene/obj.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (bool allow_nonfinite : {false, true}) {
    try {
      const rg1::scene::Mesh m = rg1::scene::parse_obj(text, "fuzz.obj", allow_nonfinite);
      if (m.indices.size() % 3 != 0 || m.normals.size() != m.positions.size()) __builtin_trap();
      for (uint32_t i : m.indices)
        if (i >= m.positions.size()) __builtin_trap();
    } catch (const rg1::scene::SceneError& e) {
      if (e.line() < 1 || e.column() < 1) __builtin_trap();
    }
  }
  return 0;
}
