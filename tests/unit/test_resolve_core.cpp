// Resolve.*: the functional resolve core (rows through planar channels) against the reference
// (pixel by pixel, the filter as docs/arithmetic.md states it): every byte of memory the same,
// for every mode, sample count, format and dither, on random sample planes and sizes down to
// one pixel, with padded output rows whose padding must stay untouched.
//
// The random job count is RG1_RESOLVE_JOBS (default 400; each job is up to 67x37 pixels).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "rtl_model/core/color.h"
#include "rtl_model/core/resolve_unit.h"
#include "tests/common/resolve_layout.h"

using namespace rg1::core;
using rg1::test::layout;

namespace {

uint64_t job_count() {
  const char* e = std::getenv("RG1_RESOLVE_JOBS");
  const unsigned long long v = e && *e ? std::strtoull(e, nullptr, 10) : 0;
  return v ? v : 400;
}

// Runs both from the same random memory; the first differing byte, or "".
std::string compare(const ResolveJob& j, std::mt19937& rng, bool saturated) {
  VideoMemory init(j.out_base + j.out_pitch * j.height + 64);
  for (uint32_t a = 0; a < init.size(); ++a) {
    // Saturated memory (every byte 0 or 255) drives the sums to their ends.
    *init.raw(a) = static_cast<uint8_t>(saturated ? (rng() & 1 ? 255 : 0) : rng());
  }
  VideoMemory ref = init, core = init;
  ResolveResult rr, rc;
  ResolveUnitReference reference;
  ResolveUnitCore fast;
  const bool ok_ref = reference.resolve(j, ref, rr), ok_core = fast.resolve(j, core, rc);
  if (ok_ref != ok_core) return "accepted by one and refused by the other";
  if (rr.pixels != rc.pixels) return "pixel counts differ";
  for (uint32_t a = 0; a < init.size(); ++a)
    if (*ref.raw(a) != *core.raw(a))
      return "byte " + std::to_string(a) + " differs (reference " + std::to_string(*ref.raw(a)) + ", core " +
             std::to_string(*core.raw(a)) + "); " + std::to_string(j.width) + "x" + std::to_string(j.height) +
             " mode " + std::to_string(int(j.mode)) + " count " + std::to_string(j.count) + " rgb565 " +
             std::to_string(j.rgb565) + " dither " + std::to_string(j.dither);
  return "";
}

}  // namespace

TEST(Resolve, CoreMatchesTheReferenceOnRandomJobs) {
  std::mt19937 rng(20261225);
  const AaMode modes[] = {AaMode::None, AaMode::Grid2x2, AaMode::Grid4x4, AaMode::Rotated4, AaMode::Random, AaMode::Quincunx};
  const uint64_t n = job_count();
  for (uint64_t i = 0; i < n; ++i) {
    const AaMode mode = modes[i % 6];
    const uint32_t count = 1 + static_cast<uint32_t>(rng() % 16);
    const uint32_t w = 1 + static_cast<uint32_t>(rng() % 67), h = 1 + static_cast<uint32_t>(rng() % 37);
    const ResolveJob j = layout(w, h, mode, count, rng() & 1, rng() & 1, static_cast<uint32_t>(rng() % 3));
    const std::string d = compare(j, rng, i % 5 == 0);
    ASSERT_EQ(d, "") << "job " << i;
  }
}

// Directed: one pixel, one row, one column, the widths around a 16-byte vector, every count of
// a box, saturated samples (the largest sums), each with and without dither in both formats.
TEST(Resolve, CoreMatchesTheReferenceOnDirectedShapes) {
  std::mt19937 rng(7);
  const uint32_t sizes[][2] = {{1, 1}, {1, 9}, {9, 1}, {2, 2}, {7, 3}, {8, 2}, {9, 4}, {15, 2}, {16, 3}, {17, 2}, {640, 2}};
  for (const auto& sz : sizes)
    for (int fmt = 0; fmt < 2; ++fmt)
      for (int dither = 0; dither < 2; ++dither) {
        for (uint32_t count = 1; count <= 16; ++count)
          for (int sat = 0; sat < 2; ++sat) {
            const ResolveJob j = layout(sz[0], sz[1], AaMode::Random, count, fmt, dither, 1);
            ASSERT_EQ(compare(j, rng, sat), "");
          }
        for (int sat = 0; sat < 2; ++sat) {
          const ResolveJob j = layout(sz[0], sz[1], AaMode::Quincunx, 2, fmt, dither, 2);
          ASSERT_EQ(compare(j, rng, sat), "");
        }
      }
}

// A job either refuses (overlap, outside memory, bad count) does not run in the other either.
TEST(Resolve, CoreRefusesWhatTheReferenceRefuses) {
  std::mt19937 rng(3);
  ResolveJob j = layout(8, 4, AaMode::Grid2x2, 4, false, false, 0);
  j.out_base = j.sample_base + 16;  // overlaps the planes
  EXPECT_EQ(compare(j, rng, false), "");
  j = layout(8, 4, AaMode::Random, 17, true, false, 0);  // 17 samples: no such box
  EXPECT_EQ(compare(j, rng, false), "");
  VideoMemory small(256);
  ResolveUnitCore core;
  ResolveResult r;
  EXPECT_FALSE(core.resolve(layout(64, 64, AaMode::Quincunx, 2, false, false, 0), small, r));
}
