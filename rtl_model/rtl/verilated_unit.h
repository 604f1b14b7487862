// One verilated model in a context of its own, as every RTL wrapper holds it: built and reset
// (rst_ni low for two clocks with the inputs `quiet` lowers), made the thread's current context
// before each use, finished and freed on destruction, with an FST wave that is off until opened.
#pragma once

#include <memory>

#include "rtl_model/rtl/fst_wave.h"
#include "verilated.h"

namespace rg1::rtl {

template <class Top>
struct VerilatedUnit {
  template <class Quiet>
  VerilatedUnit(const char* name, Quiet quiet) {
    ctx.debug(0);
    ctx.randReset(0);
    current();
    top = std::make_unique<Top>(&ctx, name);
    top->rst_ni = 0;
    top->clk_i = 0;
    quiet(*top);
    for (int i = 0; i < 2; ++i) {  // reset clocks: not counted
      top->clk_i = 0;
      top->eval();
      top->clk_i = 1;
      top->eval();
    }
    top->rst_ni = 1;
    top->eval();
  }
  ~VerilatedUnit() {
    wave.close();
    current();
    top->final();
    top.reset();
  }
  VerilatedUnit(const VerilatedUnit&) = delete;
  VerilatedUnit& operator=(const VerilatedUnit&) = delete;

  // Verilator reaches some context state through a thread-local "current context" (the model's
  // scopes unregister through it on destruction, assertions report through it). With several
  // units alive, or one destroyed, it may point at another instance's context, or a dead one;
  // so every entry point makes this one current first.
  void current() { Verilated::threadContextp(&ctx); }

  VerilatedContext ctx;
  std::unique_ptr<Top> top;
  FstWave wave;  // off until opened (trace_to)
};

}  // namespace rg1::rtl
