// libFuzzer: the scene loader on any bytes (JSON syntax, every key, value and limit). A malformed
// scene must end in a SceneError with a position, never a crash, a hang or a sanitizer report.
// OBJ paths in a fuzzed scene resolve against tests/fuzz/corpus_obj_files/, a fixed folder.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scene/loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rg1::scene::Scene s = rg1::scene::parse_scene(text, "fuzz.json", RG1_FUZZ_OBJ_DIR);
    if (s.objects.empty()) __builtin_trap();  // the loader promises at least one object
  } catch (const rg1::scene::SceneError& e) {
    if (e.line() < 1 || e.column() < 1) __builtin_trap();  // every text error has a position
  }
  return 0;
}
