// The `functional` fidelity: the cores back to back, no kernel, no time. Every FIFO write is
// executed at once, so the FIFO never fills and status always reads idle.
#pragma once

#include <cstdint>
#include <vector>

#include "rtl_model/chip/command_processor.h"
#include "rtl_model/chip/host_if.h"

namespace rg1::chip {

struct ChipConfig {
  uint32_t memory_bytes = 4u << 20;  // 4 MiB, the default board
  int color_bias_lsb = 0;            // fault injection for validation tests; 0 on a real board
  uint32_t vertex_cache_entries = CommandProcessor::kDefaultVertexCacheEntries;
};

class FunctionalChip : private ImmediateSource {
 public:
  explicit FunctionalChip(const ChipConfig& cfg = {});

  BusStatus write32(uint32_t addr, uint32_t data);
  BusStatus read32(uint32_t addr, uint32_t& data);

  // What scanout shows now, as RGBA8 rows top to bottom (a debug port, no bus cost).
  std::vector<uint8_t> capture_front(int& width, int& height) const;
  const HostInterface& host() const { return host_; }
  CommandProcessor& processor() { return cp_; }
  const CommandProcessor& processor() const { return cp_; }

 private:
  uint32_t status() override;
  uint32_t vsync_count() override { return vsyncs_; }
  uint32_t fence_done() override { return cp_.fence_done(); }
  uint32_t counter(uint32_t index) override { return cp_.counters().v[index]; }
  void reset_counters() override { cp_.counters().reset(); }
  bool read_memory(uint32_t offset, uint32_t& value) override { return cp_.memory().read32(offset, value); }

  CommandProcessor cp_;
  HostInterface host_;
  uint32_t vsyncs_ = 0;
};

// Front buffer of a command processor as RGBA8 (shared by every fidelity's capture).
std::vector<uint8_t> read_display_buffer(const CommandProcessor& cp, uint32_t buffer, int& width, int& height);

}  // namespace rg1::chip
