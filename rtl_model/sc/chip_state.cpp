#include "rtl_model/sc/chip_state.h"

#include <cmath>

namespace rg1::sc {

uint64_t cycle_ps_of(const TimingConfig& cfg) { return static_cast<uint64_t>(std::llround(1e12 / cfg.core_clock_hz)); }
uint64_t memory_cycle_ps_of(const TimingConfig& cfg) {
  return cfg.memory_clock_hz > 0 ? static_cast<uint64_t>(std::llround(1e12 / cfg.memory_clock_hz)) : cycle_ps_of(cfg);
}

ChipState::ChipState(const TimingConfig& c, const chip::ChipConfig& chip_cfg, chip::ImmediateSource& src)
    : cfg(c), cycle_ps(cycle_ps_of(c)), cp(chip_cfg.memory_bytes, chip_cfg.color_bias_lsb, chip_cfg.vertex_cache_entries), host(src),
      cmd(c.cmd_fifo_entries), mem(c.memory, memory_cycle_ps_of(c)) {
  for (auto& f : into) f = std::make_unique<BatchFifo>(c.unit_fifo_batches);
}

}  // namespace rg1::sc
