// The Z unit as a swappable part: one span's depth work in, a pass mask and counts out. The C++
// core (ZUnitCore, below) and the verilated RTL (rtl::ZUnitRtl, rtl_model/rtl/zunit_rtl.h) both
// implement it, so shade_span() or a SystemC shell can take either (docs/rtl.md, "Swapping").
#pragma once

#include <cstdint>
#include <cstring>

#include "rtl_model/core/memory.h"
#include "rtl_model/core/zunit.h"

namespace rg1::core {

// The Z part of a span, as shade_span() sees it.
struct ZSpan {
  uint32_t addr = 0;   // byte address of the first sample's depth, a multiple of its size
  uint32_t count = 0;  // samples, at consecutive depth addresses
  int64_t z = 0;       // Z plane value at the first sample: 16.8 or 24.8, plus kPlaneExtraBits
  int64_t dz = 0;      // its step per sample
  DepthFunc func = DepthFunc::LessEqual;
  bool test = true, write = true, z24 = false;
};

struct ZSpanResult {
  uint32_t z_failed = 0, z_writes = 0;      // the Z_FAILED and Z_WRITES counter increments
  uint64_t cycles = 0;                      // time the implementation took; 0 when untimed
  uint32_t mem_reads = 0, mem_writes = 0;   // 32-bit Z memory transfers; 0 when not modelled
};

class ZUnit {
 public:
  virtual ~ZUnit() = default;
  // Tests and writes the span's samples in order, in `mem`. pass[i] (count bytes) is 1 when
  // sample i goes on to colour write. Returns false, and touches nothing, when the depth row lies
  // outside `mem` or `addr` is not a multiple of the sample size.
  virtual bool process_span(const ZSpan& s, VideoMemory& mem, uint8_t* pass, ZSpanResult& r) = 0;
};

// The functional core: the Z steps of shade_span(), one sample at a time, untimed.
class ZUnitCore final : public ZUnit {
 public:
  bool process_span(const ZSpan& s, VideoMemory& mem, uint8_t* pass, ZSpanResult& r) override {
    const uint32_t zb = s.z24 ? 4u : 2u;
    r = ZSpanResult{};
    if (s.addr % zb != 0 || !mem.contains(s.addr, s.count * zb)) return false;
    if (!(s.test || s.write)) {
      std::memset(pass, 1, s.count);
      return true;
    }
    if (s.z24) {
      run<uint32_t, true>(s, mem.raw(s.addr), pass, r);
    } else {
      run<uint16_t, false>(s, mem.raw(s.addr), pass, r);
    }
    return true;
  }

 private:
  // One loop per storage word, so the format is not re-tested at every sample.
  template <typename Word, bool kZ24>
  static void run(const ZSpan& s, uint8_t* row, uint8_t* pass, ZSpanResult& r) {
    int64_t z = s.z;
    for (uint32_t i = 0; i < s.count; ++i, z += s.dz) {
      const uint32_t zin = depth_from_plane(z, kZ24);
      Word stored;
      std::memcpy(&stored, row + i * sizeof(Word), sizeof(Word));
      if (s.test && !depth_pass(s.func, zin, stored)) {
        pass[i] = 0;
        ++r.z_failed;
        continue;
      }
      pass[i] = 1;
      if (s.write) {
        const Word w = static_cast<Word>(zin);
        std::memcpy(row + i * sizeof(Word), &w, sizeof(Word));
        ++r.z_writes;
      }
    }
  }
};

}  // namespace rg1::core
