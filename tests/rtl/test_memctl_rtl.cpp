// The SDRAM controller's RTL (rtl::MemCtlRtl) against its C++ reference (mem::SdramController):
// every meaningful output equal in every cycle (mem::Lockstep), so grant order, completion cycle
// and data agree; every word read equal to the last one written there in grant order
// (mem::drive); and directed timing checks that pin each rule of docs/rtl.md to the cycle.
//   RG1_MEMCTL_REQUESTS=1000000 build/tests/rtl/rg1_rtl_tests --gtest_filter='Rtl.MemCtl*Random*'
// runs the full count (CI default: 30 000).
#include <gtest/gtest.h>

#include <cstdint>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtl_model/mem/sdram_controller.h"
#include "rtl_model/mem/traffic.h"
#include "rtl_model/rtl/memctl_rtl.h"
#include "tests/rtl/fst_check.h"
#include "rtl_model/sc/cost_model.h"
#include "rtl_model/sc/dram_pages.h"
#include "sim/scene/loader.h"
#include "tests/rtl/memctl_calibration.h"

namespace {

using rg1::mem::Burst;
using rg1::mem::BurstResult;
using rg1::mem::DriveOptions;
using rg1::mem::DriveStats;
using rg1::mem::Lockstep;
using rg1::mem::MemCtlConfig;
using rg1::mem::MemCtlIn;
using rg1::mem::MemCtlOut;
using rg1::mem::SdramController;
using rg1::mem::WordArray;
using rg1::rtl::MemCtlRtl;

constexpr uint32_t kRowWords = 256;  // 2048-byte rows of 8-byte words
constexpr uint32_t kMiss = 6;

uint64_t requests_from_env(uint64_t fallback) {
  const char* e = std::getenv("RG1_MEMCTL_REQUESTS");
  if (!e || !*e) return fallback;
  return std::strtoull(e, nullptr, 10);
}

// Word address of column `col` of row `row` (row r is in bank r % 4).
uint32_t at(uint32_t row, uint32_t col) { return row * kRowWords + col; }

Burst burst(uint8_t port, bool write, uint32_t addr, uint32_t words, uint64_t not_before = 0) {
  Burst b;
  b.port = port;
  b.write = write;
  b.addr = addr;
  b.words = words;
  b.not_before = not_before;
  return b;
}

struct Played {
  DriveStats st;
  std::vector<BurstResult> res;
};

// Plays the bursts through the RTL and the reference in lockstep, and through the reference
// alone; both must give the same results.
Played both(const std::vector<Burst>& v, const DriveOptions& opt = {}, uint32_t array_words = 16 * kRowWords) {
  MemCtlRtl rtl;
  SdramController ref;
  Lockstep pair(rtl, ref);
  WordArray a(array_words);
  Played r;
  r.st = rg1::mem::drive(pair, v, a, opt, &r.res);
  EXPECT_EQ(pair.compared(), r.st.cycles);

  SdramController alone;
  WordArray b(array_words);
  std::vector<BurstResult> res2;
  const DriveStats st2 = rg1::mem::drive(alone, v, b, opt, &res2);
  EXPECT_EQ(st2.cycles, r.st.cycles);
  EXPECT_TRUE(a == b) << "final memory differs";
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(res2[i].grant, r.res[i].grant) << "burst " << i;
    EXPECT_EQ(res2[i].done, r.res[i].done) << "burst " << i;
  }
  return r;
}

std::vector<Burst> random_traffic(uint64_t n, std::mt19937_64& rng, bool dense) {
  std::vector<Burst> v;
  v.reserve(n);
  uint64_t t[rg1::mem::kPortCount] = {};
  for (uint64_t i = 0; i < n; ++i) {
    Burst b;
    b.port = static_cast<uint8_t>(rng() % rg1::mem::kPortCount);
    b.write = rng() % 2 == 0;
    // A few rows per bank (hits, misses, bank conflicts), now and then the top rows of the
    // address space (the whole row tag compared); column and length anywhere inside the row.
    const uint32_t row = rng() % 16 == 0 ? 0x1FFFF0u + static_cast<uint32_t>(rng() % 16)
                                         : static_cast<uint32_t>(rng() % 12);
    const uint32_t col = static_cast<uint32_t>(rng() % kRowWords);
    uint32_t words = 1 + static_cast<uint32_t>(rng() % 16);
    if (col + words > kRowWords) words = kRowWords - col;
    b.addr = at(row, col);
    b.words = words;
    b.random_strb = rng() % 2 == 0;
    // Ports offer in bursts of activity: mostly at once, sometimes after a gap.
    const uint64_t gap = dense ? (rng() % 4 == 0 ? rng() % 8 : 0) : rng() % 64;
    t[b.port] += gap;
    b.not_before = t[b.port];
    if (i > 8 && rng() % 8 == 0) b.after = static_cast<int64_t>(i - 1 - rng() % 8);
    v.push_back(b);
  }
  return v;
}

TEST(Rtl, MemCtlRandomTrafficFromAllClientsMatchesTheReference) {
  const uint64_t total = requests_from_env(30000);
  std::mt19937_64 rng(2026);
  uint64_t done = 0, cycles = 0;
  int round = 0;
  while (done < total) {
    const uint64_t n = std::min<uint64_t>(total - done, 5000);
    DriveOptions opt;
    opt.seed = 100 + static_cast<uint64_t>(round);
    opt.rsp_stall = static_cast<uint32_t>(round % 4) * 60;  // 0, 60, 120, 180 in 256
    const Played r = both(random_traffic(n, rng, round % 3 != 2), opt, 12 * kRowWords);
    EXPECT_GT(r.st.row_misses, 0u);
    EXPECT_GT(r.st.words_read, 0u);
    EXPECT_GT(r.st.words_written, 0u);
    cycles += r.st.cycles;
    done += n;
    ++round;
    if (HasFailure()) break;
  }
  std::printf("  %llu requests, %llu cycles compared\n", static_cast<unsigned long long>(done),
              static_cast<unsigned long long>(cycles));
}

TEST(Rtl, MemCtlEveryBurstLengthHitAndMissReadAndWrite) {
  // One burst alone: granted in the cycle it is offered; a miss adds kMiss dead cycles; a write
  // is done with its last beat, a read two cycles after it (array, response buffer).
  for (uint32_t w = 1; w <= 16; ++w) {
    for (bool write : {false, true}) {
      // Open row 3 first (a 1-word write), then the burst to the same row (hit) or to row 7,
      // the same bank (miss).
      for (bool hit : {true, false}) {
        std::vector<Burst> v = {burst(6, true, at(3, 0), 1), burst(1, write, at(hit ? 3 : 7, 16), w, 40)};
        const Played r = both(v);
        ASSERT_EQ(r.res[0].grant, 0u);
        ASSERT_EQ(r.res[0].done, kMiss + 1);
        const uint64_t first_beat = 40 + 1 + (hit ? 0 : kMiss);
        EXPECT_EQ(r.res[1].grant, 40u) << w;
        EXPECT_EQ(r.res[1].done, first_beat + w - 1 + (write ? 0 : 2)) << "words " << w << " write " << write << " hit " << hit;
        EXPECT_EQ(r.st.row_misses, hit ? 1u : 2u);
        EXPECT_EQ(r.st.busy, kMiss + 1 + w + (hit ? 0 : kMiss));
      }
    }
  }
}

TEST(Rtl, MemCtlBackToBackSameRowHasNoBubble) {
  // The next burst is granted in the last beat of the one before: the bus never idles.
  std::vector<Burst> v;
  for (uint32_t i = 0; i < 16; ++i) v.push_back(burst(3, i % 2 == 0, at(5, i * 16), 16));
  const Played r = both(v);
  for (uint32_t i = 1; i < 16; ++i) EXPECT_EQ(r.res[i].grant, r.res[i - 1].done - (v[i - 1].write ? 0 : 2)) << i;
  EXPECT_EQ(r.st.row_misses, 1u);
  EXPECT_EQ(r.st.busy, kMiss + 256u);
}

TEST(Rtl, MemCtlBankConflictsCostAMissEachAndOtherBanksKeepTheirRows) {
  // Rows 0 and 4 share bank 0: alternating costs a miss every time. Rows 0 and 1 are in banks 0
  // and 1: after the first two misses both stay open.
  for (bool conflict : {true, false}) {
    std::vector<Burst> v;
    for (uint32_t i = 0; i < 10; ++i) v.push_back(burst(2, true, at(i % 2 ? (conflict ? 4 : 1) : 0, i), 8));
    const Played r = both(v);
    const uint64_t misses = conflict ? 10 : 2;
    EXPECT_EQ(r.st.row_misses, misses);
    EXPECT_EQ(r.st.busy, 80 + kMiss * misses);
    EXPECT_EQ(r.res.back().done, r.st.busy);  // granted at 0, never idle: done at cycle busy
  }
}

TEST(Rtl, MemCtlRoundRobinAmongTheRestAndScanoutFirst) {
  // Ports 1..6 all ask at cycle 0, two bursts each: served 1..6, 1..6. Scanout asks at 31 and is
  // served at the next grant slot, ahead of everyone waiting; round robin continues after it.
  std::vector<Burst> v;
  for (uint8_t rep = 0; rep < 2; ++rep)
    for (uint8_t p = 1; p < 7; ++p) v.push_back(burst(p, true, at(2, rep * 64 + p * 8), 4));
  v.push_back(burst(0, false, at(2, 200), 4, 31));
  const Played r = both(v);
  // Grant slots: 0 (then a miss), 10, 14, 18, ..., 30, 34: each burst takes 4 beats.
  std::vector<std::pair<uint64_t, size_t>> order;
  for (size_t i = 0; i < v.size(); ++i) order.emplace_back(r.res[i].grant, i);
  std::sort(order.begin(), order.end());
  const std::vector<size_t> expected = {0, 1, 2, 3, 4, 5, 6, 12, 7, 8, 9, 10, 11};
  ASSERT_EQ(order.size(), expected.size());
  for (size_t k = 0; k < order.size(); ++k) EXPECT_EQ(order[k].second, expected[k]) << "slot " << k;
  EXPECT_EQ(r.res[0].grant, 0u);
  EXPECT_EQ(r.res[1].grant, kMiss + 4);
  EXPECT_EQ(r.res[12].grant, kMiss + 4 * 7);  // offered at 31, the next slot is the last beat at 34
}

TEST(Rtl, MemCtlScanoutPreemptsAStreamThatArrivedFirst) {
  // A long colour-write stream; scanout's reads each go at the next slot after they are offered.
  std::vector<Burst> v;
  for (uint32_t i = 0; i < 64; ++i) v.push_back(burst(3, true, at(8 + i / 16, (i % 16) * 16), 16));
  for (uint32_t k = 0; k < 4; ++k) v.push_back(burst(0, false, at(40 + k, 0), 16, 100 + 150 * k));
  const Played r = both(v);
  for (size_t k = 64; k < v.size(); ++k) {
    EXPECT_GE(r.res[k].grant, v[k].not_before);
    EXPECT_LE(r.res[k].grant, v[k].not_before + 16 + kMiss) << "scanout burst " << k - 64;
  }
}

TEST(Rtl, MemCtlReadsWaitForResponseRoomAndStallsChangeOnlyTime) {
  // The same reads with the clients always ready and stalled: same data (drive checks every
  // word), same grant order within a port, more cycles.
  std::vector<Burst> v;
  for (uint32_t i = 0; i < 40; ++i) v.push_back(burst(static_cast<uint8_t>(1 + i % 3), i % 5 == 0, at(i % 8, (i * 16) % 256), 16));
  DriveOptions fast, slow;
  slow.rsp_stall = 230;
  const Played a = both(v, fast), b = both(v, slow);
  EXPECT_GT(b.st.cycles, a.st.cycles);
  EXPECT_EQ(a.st.words_read, b.st.words_read);

  // A client that never takes its responses gets two 16-word reads granted (32 words of room),
  // and the third waits while the others go on.
  MemCtlRtl rtl;
  SdramController ref;
  Lockstep pair(rtl, ref);
  MemCtlIn in;
  MemCtlOut out;
  uint32_t grants = 0, other = 0;
  for (int cycle = 0; cycle < 200; ++cycle) {
    in.c[1].req_valid = grants < 3;
    in.c[1].req_addr = at(1, (grants * 16) % 256);
    in.c[1].req_len = 15;
    in.c[1].rsp_ready = false;
    in.c[2].req_valid = true;
    in.c[2].req_write = true;
    in.c[2].req_addr = at(2, 0);
    in.c[2].req_len = 3;
    in.c[2].wr_strb = 0xFF;
    pair.step(in, out);
    if (out.c[1].req_ready) ++grants;
    if (out.c[2].req_ready) ++other;
  }
  EXPECT_EQ(grants, 2u);
  EXPECT_GT(other, 30u);
}

TEST(Rtl, MemCtlBusyAndMissesEqualTheCostModelForOneInOrderStream) {
  // One client, bursts back to back: the RTL's busy cycles are exactly the approx model's
  // memory_cycles() over the same words, with DramPages counting the same misses.
  std::mt19937_64 rng(7);
  std::vector<Burst> v;
  rg1::sc::MemoryParams mp;
  rg1::sc::DramPages pages(mp);
  rg1::sc::MemTraffic t;
  for (int i = 0; i < 2000; ++i) {
    const uint32_t row = static_cast<uint32_t>(rng() % 24), col = static_cast<uint32_t>(rng() % 256);
    const uint32_t words = std::min<uint32_t>(1 + static_cast<uint32_t>(rng() % 16), 256 - col);
    v.push_back(burst(3, rng() % 2 == 0, at(row, col), words));
    t.bytes += words * 8u;
    t.row_misses += pages.touch(at(row, col) * 8, words * 8);
  }
  const Played r = both(v, {}, 24 * kRowWords);
  EXPECT_EQ(r.st.row_misses, t.row_misses);
  EXPECT_EQ(r.st.busy, rg1::sc::memory_cycles(mp, t));
}

TEST(Rtl, MemCtlSplitsByteRangesIntoRowBoundedBursts) {
  MemCtlConfig c;
  std::vector<Burst> v;
  // 20 bytes from byte 2044: 4 bytes at the end of row 0, then 16 in row 1.
  rg1::mem::split_bursts(3, true, 2044, 20, c, v);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].addr, 255u);
  EXPECT_EQ(v[0].words, 1u);
  EXPECT_EQ(v[0].first_strb, 0xF0);
  EXPECT_EQ(v[1].addr, 256u);
  EXPECT_EQ(v[1].words, 2u);
  EXPECT_EQ(v[1].first_strb, 0xFF);
  EXPECT_EQ(v[1].last_strb, 0xFF);
  v.clear();
  // 300 words from word 10: cut at 16 words and at the row end (word 256).
  rg1::mem::split_bursts(0, false, 80, 2400, c, v);
  uint32_t words = 0;
  for (const Burst& b : v) {
    EXPECT_LE(b.words, 16u);
    EXPECT_LE(b.addr % 256 + b.words, 256u);
    EXPECT_EQ(b.addr, 10 + words);
    words += b.words;
  }
  EXPECT_EQ(words, 300u);
  v.clear();
  rg1::mem::split_bursts(1, true, 3, 2, c, v);  // bytes 3..4 of word 0
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].first_strb & v[0].last_strb, 0x18);
}

TEST(Rtl, MemCtlRefusesRowCrossingBurstsAndOtherParameters) {
  MemCtlIn in;
  MemCtlOut out;
  in.c[4].req_valid = true;
  in.c[4].req_addr = at(3, 250);
  in.c[4].req_len = 7;  // words 250..257: leaves the row
  MemCtlRtl rtl;
  SdramController ref;
  EXPECT_THROW(rtl.step(in, out), std::invalid_argument);
  EXPECT_THROW(ref.step(in, out), std::invalid_argument);
  MemCtlConfig c;
  c.banks = 8;
  EXPECT_THROW(MemCtlRtl{c}, std::invalid_argument);
  EXPECT_NO_THROW(SdramController{c});
  c.banks = 3;
  EXPECT_THROW(SdramController{c}, std::invalid_argument);
  c = MemCtlConfig{};
  c.rsp_depth = 8;
  EXPECT_THROW(SdramController{c}, std::invalid_argument);
}

}  // namespace

namespace {

// The demo at a quarter of its pixels: the Z and colour traffic the chip really issues.
rg1::calib::CapturedTraffic demo_traffic(bool span_words) {
  rg1::scene::Scene s = rg1::scene::load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json");
  s.viewport = {320, 240};
  rg1::sc::TimingConfig cfg;
  cfg.memory.span_words = span_words;
  return rg1::calib::capture(s, cfg);
}

}  // namespace

TEST(Rtl, MemCtlDemoTrafficInFunctionalOrderMissesWhereTheApproxPageModelDoes) {
  // In the order the approx page model replays, the RTL opens exactly the rows DramPages counts,
  // and with span_words approx charges exactly the RTL's busy cycles. The default per-batch
  // charge rounds bytes, not bursts, to bus words, and counts only the written samples of a
  // write, so it charges less.
  const rg1::calib::CapturedTraffic t = demo_traffic(false);
  const rg1::calib::ApproxCharge sw = demo_traffic(true).approx;
  ASSERT_GT(t.bursts.size(), 5000u);
  MemCtlRtl rtl;
  SdramController ref;
  Lockstep pair(rtl, ref);
  const rg1::calib::PlayResult r = rg1::calib::play(pair, t.bursts, 1, 4u << 20);
  EXPECT_EQ(r.st.row_misses, t.approx.misses);
  EXPECT_EQ(r.st.busy, r.words + kMiss * r.st.row_misses);  // no dead cycle beyond the misses
  EXPECT_LT(t.approx.words, r.words);
  EXPECT_EQ(sw.misses, r.st.row_misses);
  EXPECT_EQ(sw.words, r.words);
  EXPECT_EQ(sw.cycles, r.st.busy);
}

TEST(Rtl, MemCtlDemoTrafficFromConcurrentClientsAgreesWithTheReference) {
  // Z read, Z write and colour write each run up to 8 bursts ahead: arbitration interleaves them
  // and opens more rows than the functional order does.
  const rg1::calib::CapturedTraffic t = demo_traffic(false);
  MemCtlRtl rtl;
  SdramController ref;
  Lockstep pair(rtl, ref);
  const rg1::calib::PlayResult r = rg1::calib::play(pair, t.bursts, 8, 4u << 20);
  EXPECT_GT(r.st.row_misses, t.approx.misses);
  EXPECT_EQ(r.st.busy, r.words + kMiss * r.st.row_misses);
  EXPECT_EQ(pair.compared(), r.st.cycles);
}

TEST(Rtl, MemCtlBusWordsCountTheWordsABurstCovers) {
  // sc::bus_words (the span_words charge) against the splitter the RTL traffic comes from.
  const rg1::sc::MemoryParams mp;
  const MemCtlConfig c;
  std::mt19937_64 rng(11);
  for (int i = 0; i < 5000; ++i) {
    const uint32_t addr = static_cast<uint32_t>(rng() % 100000), len = static_cast<uint32_t>(rng() % 3000);
    std::vector<Burst> v;
    rg1::mem::split_bursts(1, false, addr, len, c, v);
    uint64_t words = 0;
    for (const Burst& b : v) words += b.words;
    ASSERT_EQ(rg1::sc::bus_words(mp, addr, len), words) << addr << " + " << len;
  }
  EXPECT_EQ(rg1::sc::bus_words(mp, 6, 4), 2u);  // bytes 6..9: words 0 and 1
  EXPECT_EQ(rg1::sc::bus_words(mp, 8, 8), 1u);
  EXPECT_EQ(rg1::sc::bus_words(mp, 8, 0), 0u);
  rg1::sc::MemTraffic t;
  t.bytes = 4;
  t.words = 2;
  t.row_misses = 1;
  EXPECT_EQ(rg1::sc::memory_cycles(mp, t), 2u + 6u);  // counted words win over bytes
  t.words = 0;
  EXPECT_EQ(rg1::sc::memory_cycles(mp, t), 1u + 6u);
}

// The timing model plays each request with BurstPlayer, not drive(): the same bursts in issue
// order must give drive()'s grant and done cycles, cycle count and counters, call after call on
// one controller (open rows, the round-robin pointer and the counters carry over), on both
// models, with the RTL and the reference in lockstep under the player.
TEST(Rtl, MemCtlPlayerTimesLikeDrive) {
  std::mt19937_64 rng(0x9147E5);
  SdramController by_drive, ref;
  MemCtlRtl rtl;
  Lockstep pair(rtl, ref);
  rg1::mem::BurstPlayer player;
  WordArray a(16 * kRowWords);
  uint64_t calls = 0, bursts = 0;
  for (int call = 0; call < 400; ++call) {
    // A request: 0 to 40 bursts from one to three ports (a unit's clients), reads and writes,
    // partial strobes, anywhere in a few rows (hits, misses, bank conflicts).
    std::vector<Burst> v;
    const uint32_t n = call % 50 == 0 ? 0 : 1 + static_cast<uint32_t>(rng() % 40);
    const uint32_t ports = 1 + static_cast<uint32_t>(rng() % 3);
    const uint8_t first = static_cast<uint8_t>(rng() % (rg1::mem::kPortCount - ports + 1));
    for (uint32_t i = 0; i < n; ++i) {
      const uint8_t port = static_cast<uint8_t>(first + rng() % ports);
      const uint32_t row = static_cast<uint32_t>(rng() % 10), col = static_cast<uint32_t>(rng() % kRowWords);
      uint32_t words = 1 + static_cast<uint32_t>(rng() % 16);
      if (col + words > kRowWords) words = kRowWords - col;
      Burst b = burst(port, rng() % 2 == 0, at(row, col), words);
      b.first_strb = static_cast<uint8_t>(rng());
      b.last_strb = static_cast<uint8_t>(rng());
      v.push_back(b);
    }
    if (v.empty()) continue;  // the timing model plays no empty request
    std::vector<Burst> chained = v;
    for (size_t i = 1; i < chained.size(); ++i) chained[i].after = static_cast<int64_t>(i - 1);
    std::vector<BurstResult> want, got;
    const DriveStats ws = rg1::mem::drive(by_drive, chained, a, {}, &want);
    const DriveStats gs = player.play(pair, v, got);
    ASSERT_EQ(gs.cycles, ws.cycles) << "call " << call;
    ASSERT_EQ(gs.busy, ws.busy) << "call " << call;
    ASSERT_EQ(gs.row_misses, ws.row_misses) << "call " << call;
    ASSERT_EQ(gs.words_read, ws.words_read) << "call " << call;
    ASSERT_EQ(gs.words_written, ws.words_written) << "call " << call;
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < v.size(); ++i) {
      ASSERT_EQ(got[i].grant, want[i].grant) << "call " << call << " burst " << i;
      ASSERT_EQ(got[i].done, want[i].done) << "call " << call << " burst " << i;
    }
    ASSERT_EQ(pair.cycles(), by_drive.cycles());
    ++calls;
    bursts += v.size();
  }
  EXPECT_GT(calls, 350u);
  EXPECT_GT(bursts, 7000u);
  // A bad burst is refused before anything runs.
  std::vector<BurstResult> res;
  EXPECT_THROW(player.play(ref, {burst(9, false, 0, 1)}, res), std::invalid_argument);
  EXPECT_THROW(player.play(ref, {burst(1, false, 0, 17)}, res), std::invalid_argument);
}

// BurstPlayer tells the model which clients' inputs it changed (MemCtlIn::changed) and
// MemCtlRtl copies only those; whatever another driver left on the ports must not leak into a
// play. drive() (every client copied, every cycle) and the player take turns on one RTL, in
// lockstep with the reference, and must time every call as drive() alone does on a third model.
TEST(Rtl, MemCtlPlayerAfterAnotherDriverStartsFromAllInputs) {
  std::mt19937_64 rng(0x5EED11);
  SdramController by_drive, ref;
  MemCtlRtl rtl;
  Lockstep pair(rtl, ref);
  rg1::mem::BurstPlayer player;
  WordArray a(16 * kRowWords), b(16 * kRowWords);
  for (int call = 0; call < 120; ++call) {
    std::vector<Burst> v;
    const uint32_t n = 1 + static_cast<uint32_t>(rng() % 12);
    for (uint32_t i = 0; i < n; ++i) {
      const uint8_t port = static_cast<uint8_t>(rng() % rg1::mem::kPortCount);
      const uint32_t row = static_cast<uint32_t>(rng() % 6), col = static_cast<uint32_t>(rng() % kRowWords);
      uint32_t words = 1 + static_cast<uint32_t>(rng() % 16);
      if (col + words > kRowWords) words = kRowWords - col;
      Burst x = burst(port, rng() % 2 == 0, at(row, col), words);
      x.first_strb = static_cast<uint8_t>(rng());
      x.last_strb = static_cast<uint8_t>(rng());
      v.push_back(x);
    }
    std::vector<Burst> chained = v;
    for (size_t i = 1; i < chained.size(); ++i) chained[i].after = static_cast<int64_t>(i - 1);
    std::vector<BurstResult> want, got;
    const DriveStats ws = rg1::mem::drive(by_drive, chained, a, {}, &want);
    const DriveStats gs = call % 2 ? rg1::mem::drive(pair, chained, b, {}, &got) : player.play(pair, v, got);
    ASSERT_EQ(gs.cycles, ws.cycles) << "call " << call;
    ASSERT_EQ(gs.busy, ws.busy) << "call " << call;
    ASSERT_EQ(gs.row_misses, ws.row_misses) << "call " << call;
    for (size_t i = 0; i < v.size(); ++i) {
      ASSERT_EQ(got[i].grant, want[i].grant) << "call " << call << " burst " << i;
      ASSERT_EQ(got[i].done, want[i].done) << "call " << call << " burst " << i;
    }
    ASSERT_EQ(pair.cycles(), by_drive.cycles());
  }
}

TEST(Rtl, MemCtlTraceWritesAnFstWithItsSignals) {
  const std::string path = ::testing::TempDir() + "rg1_memctl_trace.fst";
  std::remove(path.c_str());
  uint64_t clocks = 0;
  {
    MemCtlRtl rtl;
    rtl.trace_to(path);
    WordArray a(16 * kRowWords);
    rg1::mem::drive(rtl, {burst(3, true, at(1, 0), 16), burst(1, false, at(1, 0), 16)}, a);
    clocks = rtl.cycles();
  }
  // Always compiled in: every run can record, and the time is the unit's own clock count.
  rg1::rtl::test::expect_fst(path, clocks, {"clk_i", "req_valid_i[0]", "req_ready_o[0]", "mem_en_o", "mem_addr_o"});
}
