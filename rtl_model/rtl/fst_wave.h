// An FST waveform of one verilated model, switched on at run time (docs/rtl.md "Waves"). Every
// unit is verilated with FST tracing; until open() nothing is traced, so a run without a wave
// pays only the model's activity flags. Included by the wrappers' .cpp files only (Verilator's
// headers stay out of the public ones).
//
// Time is the unit's own clock count: clock c's low phase is dumped at 10c ns and its rising
// edge at 10c + 5 ns, so one clock is 10 ns (the default 100 MHz core clock) and GTKWave's time
// divided by 10 ns is the clock the unit had counted. A unit inside the rtl fidelity is clocked
// only while it has a span, so its time is its own busy clocks, not the chip's time.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "verilated.h"
#include "verilated_fst_c.h"

namespace rg1::rtl {

class FstWave {
 public:
  FstWave() = default;
  FstWave(const FstWave&) = delete;
  FstWave& operator=(const FstWave&) = delete;
  ~FstWave() { close(); }

  // Starts recording every signal of `top` into `path` (replacing it). Throws
  // std::runtime_error naming the path when it cannot be written.
  template <class Model>
  void open(VerilatedContext& ctx, Model& top, const std::string& path) {
    close();
    // The FST writer does not report a file it cannot create, so find out first.
    if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
      std::fclose(f);
    } else {
      throw std::runtime_error("cannot write the wave file '" + path + "'");
    }
    // Verilator refuses trace() unless the context asks for every signal to be computed; set
    // here, not at construction, so an untraced model runs as if built without tracing.
    ctx.traceEverOn(true);
    fst_ = std::make_unique<VerilatedFstC>();
    top.trace(fst_.get(), 99);
    fst_->set_time_unit("1ns");
    fst_->set_time_resolution("1ns");
    fst_->open(path.c_str());
    if (!fst_->isOpen()) {
      fst_.reset();
      throw std::runtime_error("cannot write the wave file '" + path + "'");
    }
  }
  void close() {
    if (fst_) fst_->close();
    fst_.reset();
  }
  bool is_open() const { return fst_ != nullptr; }

  // The two phases of clock `cycle` (the wrapper's count before the edge).
  void low(uint64_t cycle) {
    if (fst_) fst_->dump(cycle * kNsPerClock);
  }
  void high(uint64_t cycle) {
    if (fst_) fst_->dump(cycle * kNsPerClock + kNsPerClock / 2);
  }

 private:
  static constexpr uint64_t kNsPerClock = 10;
  std::unique_ptr<VerilatedFstC> fst_;
};

}  // namespace rg1::rtl
