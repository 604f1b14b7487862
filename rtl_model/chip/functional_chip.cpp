#include "rtl_model/chip/functional_chip.h"

#include <cstring>

#include "rtl_model/core/color.h"

namespace rg1::chip {

using namespace rg1::regs;

FunctionalChip::FunctionalChip(const ChipConfig& cfg) : cp_(cfg.memory_bytes, cfg.color_bias_lsb, cfg.vertex_cache_entries), host_(*this) {}

BusStatus FunctionalChip::write32(uint32_t addr, uint32_t data) {
  return host_.write(addr, data, [this](const Command& c) {
    const WorkItem w = cp_.execute(host_.decode(c.addr), c);
    if (w.kind == WorkItem::kSwap) {
      vsyncs_ += w.swap_interval;  // no time here: a swap simply consumes its vblanks
      host_.raise(0);
    }
    if (w.kind == WorkItem::kFence) host_.raise(int_status::FENCE.mask());
  });
}

BusStatus FunctionalChip::read32(uint32_t addr, uint32_t& data) { return host_.read(addr, data); }

uint32_t FunctionalChip::status() {
  return status::FIFO_FREE.put(512) | status::FRONT.put(cp_.front_buffer());
}

std::vector<uint8_t> FunctionalChip::capture_front(int& width, int& height) const {
  return read_display_buffer(cp_, cp_.front_buffer(), width, height);
}

std::vector<uint8_t> read_display_buffer(const CommandProcessor& cp, uint32_t buffer, int& width, int& height) {
  const uint32_t size = cp.reg(FB_SIZE), fmt = cp.reg(FB_FORMAT);
  width = static_cast<int>(fb_size::WIDTH.get(size));
  height = static_cast<int>(fb_size::HEIGHT.get(size));
  const bool rgb565 = fb_format::COLOR.get(fmt) == static_cast<uint32_t>(fb_format::Color::RGB565);
  const uint32_t base = cp.reg(COLOR_BASE + 4 * buffer), pitch = cp.reg(COLOR_STRIDE);
  std::vector<uint8_t> out(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
  const auto& mem = cp.memory();
  const uint32_t bpp = rgb565 ? 2 : 4;
  for (int y = 0; y < height; ++y) {
    const uint32_t row = base + static_cast<uint32_t>(y) * pitch;
    if (!mem.contains(row, static_cast<uint32_t>(width) * bpp)) break;
    const uint8_t* src = mem.raw(row);
    uint8_t* dst = &out[static_cast<size_t>(y) * static_cast<size_t>(width) * 4];
    for (int x = 0; x < width; ++x) {
      if (rgb565) {
        uint16_t v;
        std::memcpy(&v, src + x * 2, 2);
        core::unpack565(v, dst + x * 4);
      } else {
        std::memcpy(dst + x * 4, src + x * 4, 3);
      }
      dst[x * 4 + 3] = 255;
    }
  }
  return out;
}

}  // namespace rg1::chip
