// Video memory: a flat byte array with bounds-checked little-endian access. An access outside
// it is refused (false / 0) so callers can count a fault instead of corrupting the host.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

namespace rg1::core {

class VideoMemory {
 public:
  explicit VideoMemory(uint32_t bytes) : mem_(bytes, 0) {}
  uint32_t size() const { return static_cast<uint32_t>(mem_.size()); }
  bool contains(uint32_t addr, uint32_t len) const {
    return addr <= mem_.size() && len <= mem_.size() - addr;
  }
  bool write32(uint32_t addr, uint32_t v) { return put(addr, v); }
  bool write16(uint32_t addr, uint16_t v) { return put(addr, v); }
  bool read32(uint32_t addr, uint32_t& v) const { return get(addr, v); }
  bool read16(uint32_t addr, uint16_t& v) const { return get(addr, v); }
  // Unchecked access for units that validated a whole buffer once (a span, a clear).
  uint8_t* raw(uint32_t addr) { return mem_.data() + addr; }
  const uint8_t* raw(uint32_t addr) const { return mem_.data() + addr; }

 private:
  template <typename T>
  bool put(uint32_t addr, T v) {
    if (!contains(addr, sizeof(T))) return false;
    std::memcpy(mem_.data() + addr, &v, sizeof(T));
    return true;
  }
  template <typename T>
  bool get(uint32_t addr, T& v) const {
    if (!contains(addr, sizeof(T))) {
      v = 0;
      return false;
    }
    std::memcpy(&v, mem_.data() + addr, sizeof(T));
    return true;
  }
  std::vector<uint8_t> mem_;
};

}  // namespace rg1::core
