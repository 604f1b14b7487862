// A scene's bus traffic replayed into a functional chip, so the same work can be timed on chips
// built differently: the product build and builds with one feature compiled out
// (rtl_model/core/features.h). Each build of the chip lives in its own namespace (see
// sim/bench/CMakeLists.txt), so this header names nothing of rg1 and its types cross between them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace rg1bench {

// One call the driver made on the chip's bus.
struct BusOp {
  enum Kind : uint8_t { kWrite, kRead, kWaitInterrupt } kind = kWrite;
  uint32_t addr = 0, data = 0;  // kRead: the value the chip answered; kWaitInterrupt: the answer
};

// The upload and warm-up frames, then frames one after another, as the driver drove them.
struct BusRecording {
  uint32_t memory_bytes = 0;
  std::vector<BusOp> setup;
  std::vector<std::vector<BusOp>> frames;
};

// A functional chip that replays a recording: reset() builds a fresh chip and replays `setup`,
// frame(i) replays frame i (frames in order after a reset()). A read or an interrupt wait that
// answers other than it did when recorded throws std::runtime_error: the replay has diverged.
class Replayer {
 public:
  virtual ~Replayer() = default;
  virtual void reset() = 0;
  virtual void frame(size_t i) = 0;
  // Scanout as RGBA8 rows, to check that two builds drew the same.
  virtual std::vector<uint8_t> capture() const = 0;
};

// One per build: the product chip, a second copy of it (every feature in), and the chip with
// each feature compiled out.
std::unique_ptr<Replayer> make_replayer_product(const BusRecording& r);
std::unique_ptr<Replayer> make_replayer_product_copy(const BusRecording& r);
std::unique_ptr<Replayer> make_replayer_without_fog(const BusRecording& r);
std::unique_ptr<Replayer> make_replayer_without_aa(const BusRecording& r);
std::unique_ptr<Replayer> make_replayer_without_lighting(const BusRecording& r);
std::unique_ptr<Replayer> make_replayer_without_specular(const BusRecording& r);

}  // namespace rg1bench
