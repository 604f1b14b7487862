// A little reader over a libFuzzer input: each call takes the next bytes, and 0 once they run
// out, so every input is a complete (if short) program for a harness.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace rg1::fuzz {

class Input {
 public:
  Input(const uint8_t* data, size_t size) : p_(data), n_(size) {}
  bool empty() const { return n_ == 0; }
  uint8_t u8() {
    if (n_ == 0) return 0;
    --n_;
    return *p_++;
  }
  uint16_t u16() { return static_cast<uint16_t>(u8() | (u8() << 8)); }
  uint32_t u32() { return static_cast<uint32_t>(u16()) | (static_cast<uint32_t>(u16()) << 16); }
  // One of n choices (n >= 1).
  uint32_t pick(uint32_t n) { return u8() % n; }
  // A float from the input's bits: every value, NaN and infinities included.
  float f32() {
    const uint32_t b = u32();
    float f;
    std::memcpy(&f, &b, 4);
    return f;
  }

 private:
  const uint8_t* p_;
  size_t n_;
};

}  // namespace rg1::fuzz
