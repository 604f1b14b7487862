// Video memory: a flat byte array with bounds-checked little-endian access. An access outside
// it is refused (false / 0) so callers can count a fault instead of corrupting the host.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <utility>

namespace rg1::core {

class VideoMemory {
 public:
  // Zeroed by calloc, not by a fill: a board's pages come from the system already zero and are
  // touched only where the chip writes, so a 16 MiB board costs what its framebuffer uses
  // (a fill made every board cost its full size in page faults, most of a fuzz input's time).
  explicit VideoMemory(uint32_t bytes) : mem_(allocate(bytes, true)), size_(bytes) {}
  VideoMemory(const VideoMemory& o) : mem_(allocate(o.size_, false)), size_(o.size_) {
    std::memcpy(mem_.get(), o.mem_.get(), size_);
  }
  VideoMemory& operator=(const VideoMemory& o) {
    if (this != &o) *this = VideoMemory(o);
    return *this;
  }
  // A moved-from memory is empty, so every access to it is refused.
  VideoMemory(VideoMemory&& o) noexcept : mem_(std::move(o.mem_)), size_(o.size_) { o.size_ = 0; }
  VideoMemory& operator=(VideoMemory&& o) noexcept {
    mem_ = std::move(o.mem_);
    size_ = o.size_;
    o.size_ = 0;
    return *this;
  }

  uint32_t size() const { return size_; }
  bool contains(uint32_t addr, uint32_t len) const { return addr <= size_ && len <= size_ - addr; }
  bool write32(uint32_t addr, uint32_t v) { return put(addr, v); }
  bool write16(uint32_t addr, uint16_t v) { return put(addr, v); }
  bool read32(uint32_t addr, uint32_t& v) const { return get(addr, v); }
  bool read16(uint32_t addr, uint16_t& v) const { return get(addr, v); }
  // Maps every page now (each page's first byte read and written back): a tool that times a run
  // (rg1 render's real-time factor) pays the first touch of the framebuffers before the run,
  // not inside it. The contents stay as they are.
  void map_pages() {
    volatile uint8_t* const p = mem_.get();
    for (uint32_t a = 0; a < size_; a += 4096) p[a] = p[a];
  }
  // Unchecked access for units that validated a whole buffer once (a span, a clear).
  uint8_t* raw(uint32_t addr) { return mem_.get() + addr; }
  const uint8_t* raw(uint32_t addr) const { return mem_.get() + addr; }

 private:
  struct Free {
    void operator()(uint8_t* p) const { std::free(p); }
  };
  static uint8_t* allocate(uint32_t bytes, bool zero) {
    const size_t n = bytes == 0 ? 1 : bytes;  // calloc(0) may return null
    void* p = zero ? std::calloc(n, 1) : std::malloc(n);
    if (!p) throw std::bad_alloc();
    return static_cast<uint8_t*>(p);
  }
  template <typename T>
  bool put(uint32_t addr, T v) {
    if (!contains(addr, sizeof(T))) return false;
    std::memcpy(mem_.get() + addr, &v, sizeof(T));
    return true;
  }
  template <typename T>
  bool get(uint32_t addr, T& v) const {
    if (!contains(addr, sizeof(T))) {
      v = 0;
      return false;
    }
    std::memcpy(&v, mem_.get() + addr, sizeof(T));
    return true;
  }
  std::unique_ptr<uint8_t, Free> mem_;
  uint32_t size_;
};

}  // namespace rg1::core
