// Z unit: depth compare and write for one sample (Z16 or Z24 in 32-bit words).
#pragma once

#include <cstdint>

namespace rg1::core {

enum class DepthFunc : uint8_t { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

inline bool depth_pass(DepthFunc f, uint32_t incoming, uint32_t stored) {
  switch (f) {
    case DepthFunc::Never: return false;
    case DepthFunc::Less: return incoming < stored;
    case DepthFunc::Equal: return incoming == stored;
    case DepthFunc::LessEqual: return incoming <= stored;
    case DepthFunc::Greater: return incoming > stored;
    case DepthFunc::NotEqual: return incoming != stored;
    case DepthFunc::GreaterEqual: return incoming >= stored;
    case DepthFunc::Always: return true;
  }
  return false;
}

// Interpolated Z (16.8 or 24.8 plus the plane's extra fraction bits) to the stored integer,
// rounded half up and clamped to the format's range.
inline uint32_t depth_from_plane(int64_t v, bool z24) {
  const int64_t r = (v + (int64_t{1} << 23)) >> 24;
  const int64_t max = z24 ? 0xFFFFFF : 0xFFFF;
  return static_cast<uint32_t>(r < 0 ? 0 : (r > max ? max : r));
}

}  // namespace rg1::core
