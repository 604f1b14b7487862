// The Replayer of one build of the chip. Compiled once as the product build (make_replayer_
// product) and once per compiled-out feature, with rg1 renamed by the preprocessor and
// RG1BENCH_VARIANT naming the factory (sim/bench/CMakeLists.txt).
#include "sim/bench/feature_replay.h"

#include <optional>
#include <stdexcept>
#include <string>

#include "platform/functional_board.h"
#include "rtl_model/chip/functional_chip.h"

#ifndef RG1BENCH_VARIANT
#define RG1BENCH_VARIANT product
#endif
#define RG1BENCH_PASTE2(a, b) a##b
#define RG1BENCH_PASTE(a, b) RG1BENCH_PASTE2(a, b)

namespace rg1bench {

namespace {

class ChipReplayer final : public Replayer {
 public:
  explicit ChipReplayer(const BusRecording& r) : rec_(r) {}

  void reset() override {
    bus_.reset();
    chip_.emplace(rg1::chip::ChipConfig{rec_.memory_bytes});
    bus_.emplace(*chip_);
    play(rec_.setup);
  }
  void frame(size_t i) override { play(rec_.frames.at(i)); }
  std::vector<uint8_t> capture() const override {
    int w = 0, h = 0;
    return chip_->capture_front(w, h);
  }

 private:
  // The ops through the same bus the driver used (platform::FunctionalMmio), so the chip sees
  // exactly the calls it saw when they were recorded.
  void play(const std::vector<BusOp>& ops) {
    for (const BusOp& op : ops) {
      switch (op.kind) {
        case BusOp::kWrite: bus_->write(op.addr, op.data); break;
        case BusOp::kRead: {
          uint32_t v = 0;
          bus_->read(op.addr, v);
          if (v != op.data) diverged("read of " + std::to_string(op.addr), v, op.data);
          break;
        }
        case BusOp::kWaitInterrupt: {
          const uint32_t got = bus_->wait_interrupt(op.addr) ? 1u : 0u;
          if (got != op.data) diverged("interrupt wait", got, op.data);
          break;
        }
      }
    }
  }
  [[noreturn]] static void diverged(const std::string& what, uint32_t got, uint32_t want) {
    throw std::runtime_error("replay diverged: " + what + " gave " + std::to_string(got) + ", recorded " +
                             std::to_string(want));
  }

  const BusRecording& rec_;
  std::optional<rg1::chip::FunctionalChip> chip_;
  std::optional<rg1::platform::FunctionalMmio> bus_;
};

}  // namespace

std::unique_ptr<Replayer> RG1BENCH_PASTE(make_replayer_, RG1BENCH_VARIANT)(const BusRecording& r) {
  auto p = std::make_unique<ChipReplayer>(r);
  p->reset();
  return p;
}

}  // namespace rg1bench
