#include "tests/rtl/memctl_calibration.h"

#include <utility>

#include "driver/device.h"
#include "rg1/regs.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/sc/cost_model.h"
#include "rtl_model/sc/work_recorder.h"
#include "sim/render/functional_bus.h"
#include "sim/render/scene_player.h"

namespace rg1::calib {

namespace {

using namespace rg1::regs;

constexpr uint32_t kMemoryBytes = 4u << 20;  // the default board

// Sits between the command processor and the WorkRecorder: forwards every report, and turns
// each span into the bursts the Z unit and colour write issue for it, in the recorder's order
// (read the Z run, write it back, write the colour run).
class SpanBursts final : public chip::WorkObserver {
 public:
  SpanBursts(sc::WorkRecorder& rec, const mem::MemCtlConfig& mc, CapturedTraffic& out)
      : rec_(rec), mc_(mc), out_(out) {}

  void draw_begin(const chip::DrawState& ds) override {
    depth_read_ = ds.pixel.depth_test && ds.pixel.depth_func != core::DepthFunc::Never &&
                  ds.pixel.depth_func != core::DepthFunc::Always;
    zb_ = core::depth_bytes(ds.pixel.z24);
    cb_ = core::color_bytes(ds.pixel.rgb565);
    rec_.draw_begin(ds);
  }
  void span(const core::Span& s, const core::PixelState& ps, const chip::SpanWork& w) override {
    const uint32_t n = static_cast<uint32_t>(s.x1 - s.x0);
    const uint32_t y = static_cast<uint32_t>(s.y), x0 = static_cast<uint32_t>(s.x0);
    const uint32_t zaddr = ps.depth_base + y * ps.depth_pitch + x0 * zb_;
    const uint32_t caddr = ps.color_base + y * ps.color_pitch + x0 * cb_;
    // A write covers the span's words with byte strobes for the samples that passed: the bus
    // time is the span's, whatever the mask.
    if (depth_read_) mem::split_bursts(mem::kPortZRead, false, zaddr, n * zb_, mc_, out_.bursts);
    if (w.z_writes) mem::split_bursts(mem::kPortZWrite, true, zaddr, n * zb_, mc_, out_.bursts);
    if (w.written) mem::split_bursts(mem::kPortColorWrite, true, caddr, n * cb_, mc_, out_.bursts);
    ++out_.spans;
    rec_.span(s, ps, w);
  }
  void triangle(const chip::TriangleWork& t) override { rec_.triangle(t); }
  void draw_end() override { rec_.draw_end(); }

 private:
  sc::WorkRecorder& rec_;
  const mem::MemCtlConfig& mc_;
  CapturedTraffic& out_;
  bool depth_read_ = true;
  uint32_t zb_ = 2, cb_ = 4;
};

// The driver's bus: forwards to the functional chip, and around each DRAW and CLEAR does what
// the approx command unit does with the recorder (rtl_model/sc/command_unit.cpp).
class RecordingBus final : public driver::Mmio {
 public:
  RecordingBus(chip::FunctionalChip& chip, sc::WorkRecorder& rec, const sc::TimingConfig& cfg,
               const mem::MemCtlConfig& mc, CapturedTraffic& out)
      : bus_(chip), chip_(chip), rec_(rec), cfg_(cfg), mc_(mc), out_(out) {}

  driver::BusResult write(uint32_t addr, uint32_t data) override {
    if (addr == CMD_DRAW) rec_.start_draw(++draws_);
    const driver::BusResult r = bus_.write(addr, data);
    if (addr == CMD_DRAW) {
      for (const sc::WorkBatch& b : rec_.batches()) charge(b);
    } else if (addr == CMD_CLEAR) {
      charge(rec_.clear_batch(data));
      clear_bursts(data);
    }
    return r;
  }
  driver::BusResult read(uint32_t addr, uint32_t& data) override { return bus_.read(addr, data); }
  bool wait_interrupt(uint64_t timeout_ps) override { return bus_.wait_interrupt(timeout_ps); }

 private:
  void charge(const sc::WorkBatch& b) {
    for (int c = 0; c < sc::kClientCount; ++c) out_.approx_all_cycles += sc::memory_cycles(cfg_.memory, b.mem[c]);
    constexpr std::pair<int, int> kClients[] = {{sc::kZRead, mem::kPortZRead},
                                                 {sc::kZWrite, mem::kPortZWrite},
                                                 {sc::kColorWrite, mem::kPortColorWrite}};
    for (const auto& [c, port] : kClients) {
      const sc::MemTraffic& t = b.mem[c];
      const uint64_t words = sc::memory_cycles(cfg_.memory, t) - t.row_misses * cfg_.memory.row_miss_cycles;
      out_.approx.words += words;
      out_.approx.port_words[port] += words;
      out_.approx.misses += t.row_misses;
      out_.approx.cycles += sc::memory_cycles(cfg_.memory, t);
    }
  }
  // The clear's fills, as WorkRecorder::clear_batch sizes them: colour first, then depth.
  void clear_bursts(uint32_t what) {
    const chip::DrawState ds = chip_.processor().decode_draw_state();
    const uint32_t w = static_cast<uint32_t>(ds.setup.width), h = static_cast<uint32_t>(ds.setup.height);
    const uint32_t planes = static_cast<uint32_t>(ds.pattern.count);
    if (cmd_clear::COLOR.get(what)) {
      const uint32_t bytes = w * core::color_bytes(ds.pixel.rgb565) * (ds.aa ? h * planes : h);
      mem::split_bursts(mem::kPortColorWrite, true, ds.pixel.color_base, bytes, mc_, out_.bursts);
    }
    if (cmd_clear::DEPTH.get(what)) {
      const uint32_t bytes = w * core::depth_bytes(ds.pixel.z24) * h * planes;
      mem::split_bursts(mem::kPortZWrite, true, ds.pixel.depth_base, bytes, mc_, out_.bursts);
    }
    ++out_.clears;
  }

  render::FunctionalBus bus_;
  chip::FunctionalChip& chip_;
  sc::WorkRecorder& rec_;
  const sc::TimingConfig& cfg_;
  const mem::MemCtlConfig& mc_;
  CapturedTraffic& out_;
  uint32_t draws_ = 0;
};

}  // namespace

CapturedTraffic capture(const scene::Scene& s, const sc::TimingConfig& cfg) {
  mem::MemCtlConfig mc;
  mc.bus_bytes = cfg.memory.bus_bytes;
  mc.row_bytes = cfg.memory.row_bytes;
  mc.banks = cfg.memory.banks;
  mc.row_miss_cycles = cfg.memory.row_miss_cycles;
  mem::validate(mc);
  CapturedTraffic out;
  chip::FunctionalChip chip({kMemoryBytes});
  sc::WorkRecorder rec(cfg, chip.processor());
  SpanBursts spans(rec, mc, out);
  chip.processor().set_observer(&spans);
  RecordingBus bus(chip, rec, cfg, mc, out);
  driver::Device dev(bus, kMemoryBytes);
  render::ScenePlayer player(s, dev);
  player.upload();
  for (int f = 0; f < s.frames; ++f) player.frame(f);
  chip.processor().set_observer(nullptr);
  return out;
}

PlayResult play(mem::MemCtlModel& m, const std::vector<mem::Burst>& bursts, uint32_t window,
                uint32_t memory_bytes) {
  std::vector<mem::Burst> v = bursts;
  const uint32_t w = window ? window : 1;
  PlayResult r;
  for (size_t i = 0; i < v.size(); ++i) {
    v[i].after = i >= w ? static_cast<int64_t>(i - w) : -1;
    r.words += v[i].words;
  }
  mem::WordArray array(memory_bytes / m.config().bus_bytes);
  r.st = mem::drive(m, v, array);
  return r;
}

}  // namespace rg1::calib
