// libFuzzer: the capture reader on any bytes, and every capture it accepts replayed on the
// functional chip. Bad files end in CaptureError, a replay that reads something else in
// ReplayMismatch; neither may crash or hang. Most mutations break the hash, so the harness
// also repairs it on a second pass (the reader's checks past the hash get exercised too).
#include <cstddef>
#include <cstdint>
#include <string>

#include "rtl_model/chip/functional_chip.h"
#include "sim/capture/capture.h"
#include "sim/render/functional_bus.h"

namespace {

void fix_hash(std::string& b) {
  if (b.size() < 40) return;
  uint32_t h = 2166136261u;
  for (size_t i = 0; i + 16 < b.size(); ++i) h = (h ^ static_cast<unsigned char>(b[i])) * 16777619u;
  for (int k = 0; k < 4; ++k) b[b.size() - 4 + static_cast<size_t>(k)] = static_cast<char>((h >> (8 * k)) & 0xFF);
}

void read_and_replay(const std::string& bytes) {
  rg1::capture::Capture cap;
  try {
    cap = rg1::capture::parse_capture(bytes, "fuzz.rg1cap");
  } catch (const rg1::capture::CaptureError&) {
    return;
  }
  rg1::chip::FunctionalChip chip({cap.memory_bytes});
  rg1::render::FunctionalBus bus(chip);
  try {
    rg1::capture::replay(cap, bus);
  } catch (const rg1::capture::ReplayMismatch&) {
  }
  int w = 0, h = 0;
  if (chip.capture_front(w, h).size() != static_cast<size_t>(w) * static_cast<size_t>(h) * 4) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  read_and_replay(bytes);
  fix_hash(bytes);
  read_and_replay(bytes);
  return 0;
}
