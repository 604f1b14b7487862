// Timing: the host bus. Every access costs bus time, reads wait for the chip, and a write into
// a full command FIFO stalls the host and is counted.
#include <functional>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "driver/device.h"
#include "rg1/regs.h"
#include "tests/sc/approx_test_util.h"

using namespace rg1;
using namespace rg1::regs;

namespace {
constexpr uint32_t kClearAll = cmd_clear::COLOR.mask() | cmd_clear::DEPTH.mask();
uint64_t bus_ps(const sc::BusParams& p, uint32_t clocks) { return test::picoseconds(clocks / p.clock_hz); }
}  // namespace

TEST(Timing, WritesIntoAFullFifoStallTheHostAndAreCounted) {
  test::BareChip b;
  uint32_t stalls = 0, stall_cycles = 0, free_after = 0;
  b.run([&](sc::HostBus& bus) {
    platform::ApproxMmio mmio(bus, b.chip());
    driver::Device dev(mmio, 4u << 20);
    dev.configure({});
    // Each 640x480 clear keeps memory busy for milliseconds; the host writes one every 60 ns
    // and, without the driver's flow control, runs into the full FIFO.
    for (int i = 0; i < 700; ++i) bus.write32(CMD_CLEAR, kClearAll);
    free_after = status::FIFO_FREE.get(bus.read32(STATUS));
    stalls = bus.read32(FIFO_STALLS);
    stall_cycles = bus.read32(counter(Counter::HOST_STALL_CYCLES));
  });
  EXPECT_GT(stalls, 100u);
  EXPECT_LT(stalls, 700u - 512u);
  EXPECT_GT(stall_cycles, 100000u);
  EXPECT_LT(free_after, 8u);
}

TEST(Timing, TheDriversFlowControlPollsInsteadOfStalling) {
  test::BareChip b;
  uint32_t stalls = 1;
  driver::DriverStats stats;
  uint64_t host_ps = 0, writes = 0;
  b.run([&](sc::HostBus& bus) {
    platform::ApproxMmio mmio(bus, b.chip());
    driver::Device dev(mmio, 4u << 20);
    dev.configure({});
    for (int i = 0; i < 700; ++i) dev.clear(true, true, 0xFF000000u, 0xFFFF);
    stalls = bus.read32(FIFO_STALLS);
    stats = dev.stats();
    host_ps = bus.bus_ps();
    writes = bus.writes();
  });
  EXPECT_EQ(stalls, 0u);
  EXPECT_GT(stats.fifo_polls, 100u);
  // The polls are what the host spent its time on: far more than its writes cost.
  const sc::BusParams p;
  EXPECT_GT(host_ps, 10 * writes * bus_ps(p, p.write_clocks));
}

TEST(Timing, StatusReadsCostARoundTripAndWritesArePosted) {
  test::BareChip b;
  uint64_t reads_ps = 0, writes_ps = 0, kernel_ps = 0;
  b.run([&](sc::HostBus& bus) {
    const uint64_t t0 = bus.now_ps();
    for (int i = 0; i < 1000; ++i) bus.read32(STATUS);
    const uint64_t t1 = bus.now_ps();
    for (uint32_t i = 0; i < 1000; ++i) bus.write32(CLEAR_COLOR, i);
    writes_ps = bus.now_ps() - t1;
    reads_ps = t1 - t0;
    kernel_ps = sc_core::sc_time_stamp().value();
  });
  const sc::BusParams p;
  EXPECT_NEAR(static_cast<double>(reads_ps), 1000.0 * static_cast<double>(bus_ps(p, p.read_clocks)), 1000.0);
  EXPECT_NEAR(static_cast<double>(writes_ps), 1000.0 * static_cast<double>(bus_ps(p, p.write_clocks)), 1000.0);
  // Reads synchronise the host with the chip, so kernel time advanced with them; the posted
  // writes ran ahead by at most a quantum.
  EXPECT_GE(kernel_ps, reads_ps);
  EXPECT_LE(reads_ps + writes_ps - kernel_ps, test::picoseconds(p.quantum_ns * 1e-9) + bus_ps(p, p.read_clocks));
}

TEST(Timing, StatusShowsTheRealFifoLevelAndBusyBits) {
  test::BareChip b;
  uint32_t busy_status = 0, idle_status = 0;
  b.run([&](sc::HostBus& bus) {
    platform::ApproxMmio mmio(bus, b.chip());
    driver::Device dev(mmio, 4u << 20);
    dev.configure({});
    for (int i = 0; i < 40; ++i) bus.write32(CMD_CLEAR, kClearAll);
    busy_status = bus.read32(STATUS);
    bus.write32(INT_ENABLE, int_status::FENCE.mask());
    bus.write32(CMD_FENCE, 7);
    bus.wait_until(b.chip().irq_event(), [&] { return b.chip().processor().fence_done() == 7; });
    idle_status = bus.read32(STATUS);
  });
  EXPECT_LT(status::FIFO_FREE.get(busy_status), 512u - 20u);
  EXPECT_TRUE(status::BUSY.get(busy_status));
  EXPECT_TRUE(status::RASTER_BUSY.get(busy_status));
  EXPECT_EQ(status::FIFO_FREE.get(idle_status), 512u);
  EXPECT_FALSE(status::BUSY.get(idle_status));
}

TEST(Timing, BadAccessesAreBusErrorsNotCrashes) {
  test::BareChip b;
  uint32_t errors = 0, value = 0;
  b.run([&](sc::HostBus& bus) {
    bus.write32(0x0FF0, 1);            // unmapped
    value = bus.read32(MODELVIEW);     // write-only
    bus.write32(STATUS, 1);            // read-only
    errors = bus.read32(BUS_ERROR_COUNT);
  });
  EXPECT_EQ(errors, 3u);
  EXPECT_EQ(value, 0xFFFFFFFFu);
}

TEST(Timing, CounterResetZeroesTheTimingCounters) {
  test::BareChip b;
  uint32_t before = 0, after = 0, busy_after = 1;
  b.run([&](sc::HostBus& bus) {
    platform::ApproxMmio mmio(bus, b.chip());
    driver::Device dev(mmio, 4u << 20);
    dev.configure({});
    for (int i = 0; i < 4; ++i) bus.write32(CMD_CLEAR, kClearAll);
    bus.sync();
    sc_core::wait(sc_core::sc_time(20, sc_core::SC_MS));
    before = bus.read32(counter(Counter::CYCLES));
    dev.reset_counters();
    after = bus.read32(counter(Counter::CYCLES));
    busy_after = bus.read32(counter(Counter::ZUNIT_BUSY_CYCLES));
  });
  EXPECT_GT(before, 2000000u);
  EXPECT_LT(after, 1000u);
  EXPECT_EQ(busy_after, 0u);
}

namespace {
// Forwards every access and keeps each one with the host's time. It does not override poll(),
// so a poll through it is Mmio's plain loop: every read enters the kernel.
class Logged final : public driver::Mmio {
 public:
  struct Access {
    bool write;
    uint32_t addr, data;
    uint64_t ps;
    bool operator==(const Access& o) const { return write == o.write && addr == o.addr && data == o.data && ps == o.ps; }
  };
  explicit Logged(driver::Mmio& inner) : inner_(inner) {}
  driver::BusResult write(uint32_t addr, uint32_t data) override {
    log.push_back({true, addr, data, inner_.now_ps()});
    return inner_.write(addr, data);
  }
  driver::BusResult read(uint32_t addr, uint32_t& data) override {
    const uint64_t t = inner_.now_ps();
    const driver::BusResult r = inner_.read(addr, data);
    log.push_back({false, addr, data, t});
    return r;
  }
  uint64_t now_ps() override { return inner_.now_ps(); }
  bool wait_interrupt(uint64_t timeout_ps) override { return inner_.wait_interrupt(timeout_ps); }
  std::vector<Access> log;

 private:
  driver::Mmio& inner_;
};

// The same, handing polls on to the bus below (the approx board's, which skips reads).
class LoggedPolls final : public driver::Mmio {
 public:
  explicit LoggedPolls(driver::Mmio& inner) : inner_(inner), logged_(inner) {}
  driver::BusResult write(uint32_t addr, uint32_t data) override { return logged_.write(addr, data); }
  driver::BusResult read(uint32_t addr, uint32_t& data) override { return logged_.read(addr, data); }
  uint64_t now_ps() override { return inner_.now_ps(); }
  bool wait_interrupt(uint64_t timeout_ps) override { return inner_.wait_interrupt(timeout_ps); }
  uint32_t poll(uint32_t addr, uint32_t mask, const std::function<bool(uint32_t)>& done, uint64_t deadline_ps,
                uint64_t& reads) override {
    const uint64_t t = inner_.now_ps();
    const uint32_t v = inner_.poll(addr, mask, done, deadline_ps, reads);
    polls.push_back({t, v});
    return v;
  }
  std::vector<Logged::Access>& log() { return logged_.log; }
  std::vector<std::pair<uint64_t, uint32_t>> polls;

 private:
  driver::Mmio& inner_;
  Logged logged_;
};

struct PollRun {
  std::vector<Logged::Access> accesses;  // every write, and every read outside the polls
  driver::DriverStats stats;
  uint64_t bus_ps = 0, end_ps = 0, kernel_ps = 0, reads = 0, skipped = 0;
  std::vector<uint32_t> counters;
};

// A driver whose command FIFO fills: `clears` clears of the whole screen, each milliseconds of
// memory time (every `z_every`-th clears Z too), then a fence, so the host spends most of the run
// polling STATUS. `skipping`: through the approx board's poll, else read by read.
PollRun poll_heavy_run(bool skipping, const sc::TimingConfig& cfg = {}, int clears = 516, int z_every = 1) {
  test::BareChip b(cfg);
  PollRun r;
  b.run([&](sc::HostBus& bus) {
    platform::ApproxMmio mmio(bus, b.chip());
    Logged plain(mmio);
    LoggedPolls passing(mmio);
    driver::Mmio& m = skipping ? static_cast<driver::Mmio&>(passing) : plain;
    driver::Device dev(m, 4u << 20);
    dev.configure({});
    for (int i = 0; i < clears; ++i) dev.clear(true, i % z_every == 0, 0xFF000000u | static_cast<uint32_t>(i), 0xFFFF);
    dev.wait_fence(dev.fence());
    r.stats = dev.stats();
    r.bus_ps = bus.bus_ps();
    r.reads = bus.reads();
    r.skipped = bus.skipped_reads();
    r.end_ps = bus.now_ps();
    r.kernel_ps = sc_core::sc_time_stamp().value();
    for (uint32_t c = 0; c < COUNTER_COUNT; ++c) r.counters.push_back(bus.read32(COUNTER_BASE + 4 * c));
    r.accesses = skipping ? passing.log() : plain.log;
  });
  return r;
}

// Every write, and every read that is not a STATUS poll (the plain run logs its polls' reads too).
std::vector<Logged::Access> outside_polls(const PollRun& r) {
  std::vector<Logged::Access> out;
  for (const Logged::Access& a : r.accesses)
    if (a.write || a.addr != STATUS) out.push_back(a);
  return out;
}
}  // namespace

TEST(HostPoll, SkippedStatusReadsAreTheReadsTheyStandFor) {
  const PollRun every = poll_heavy_run(false), skipped = poll_heavy_run(true);
  ASSERT_GT(every.stats.fifo_polls, 100000u);  // the host did spend the run polling
  EXPECT_EQ(every.skipped, 0u);
  // Almost every poll was accounted for without the kernel ...
  EXPECT_GT(skipped.skipped, every.stats.fifo_polls * 9 / 10);
  // ... and nothing the driver or the chip can see differs: the polls' count, the bus time,
  // the time of every other access, and every counter, time-based ones included.
  EXPECT_EQ(skipped.stats.fifo_polls, every.stats.fifo_polls);
  EXPECT_EQ(skipped.stats.reads, every.stats.reads);
  EXPECT_EQ(skipped.reads, every.reads);
  EXPECT_EQ(skipped.bus_ps, every.bus_ps);
  EXPECT_EQ(skipped.end_ps, every.end_ps);
  EXPECT_EQ(skipped.kernel_ps, every.kernel_ps);
  EXPECT_EQ(skipped.counters, every.counters);
  EXPECT_EQ(outside_polls(skipped), outside_polls(every));
}

TEST(HostPoll, APollThatCannotEndStopsAtItsDeadlineWithTheReadsItWouldHaveMade) {
  // Nothing in the chip is pending (scanout off, no work): every read after the first is
  // accounted for at once, up to the deadline, as the plain loop would make them. BUSY takes
  // the skip over reads with nothing pending; FIFO_FREE alone the sleep until the FIFO gives up
  // an entry, which an empty FIFO never does.
  sc::TimingConfig cfg;
  cfg.scanout.enabled = false;
  struct Poll {
    const char* name;
    uint32_t mask;
    std::function<bool(uint32_t)> done;
    uint64_t real_reads;
  };
  const Poll polls[] = {
      {"BUSY", status::BUSY.mask(), [](uint32_t v) { return status::BUSY.get(v) != 0; }, 2},
      {"FIFO_FREE", status::FIFO_FREE.mask(), [](uint32_t v) { return status::FIFO_FREE.get(v) == 0; }, 2},
  };
  for (const Poll& poll : polls)
    for (const bool skipping : {false, true}) {
      test::BareChip b(cfg);
      uint64_t reads = 0, end_ps = 0, start_ps = 0, skipped = 0, kernel_ps = 0;
      uint32_t last = 0;
      constexpr uint64_t kDeadline = 20'000'000'000ull;  // 20 ms
      b.run([&](sc::HostBus& bus) {
        platform::ApproxMmio mmio(bus, b.chip());
        Logged plain(mmio);
        driver::Mmio& m = skipping ? static_cast<driver::Mmio&>(mmio) : plain;
        start_ps = m.now_ps();
        last = m.poll(STATUS, poll.mask, poll.done, start_ps + kDeadline, reads);
        end_ps = m.now_ps();
        kernel_ps = sc_core::sc_time_stamp().value();
        skipped = bus.skipped_reads();
      });
      const sc::BusParams p;
      const uint64_t read_ps = bus_ps(p, p.read_clocks);
      SCOPED_TRACE(std::string(poll.name) + (skipping ? ", skipping" : ", every read"));
      EXPECT_FALSE(poll.done(last));
      // The loop ends after the first read that ends at or past the deadline.
      EXPECT_EQ(reads, (kDeadline + read_ps - 1) / read_ps);
      EXPECT_EQ(end_ps - start_ps, reads * read_ps);
      // The host's keeper syncs once a quantum, skipped reads or not.
      const uint64_t quantum_ps = static_cast<uint64_t>(p.quantum_ns * 1000);
      EXPECT_EQ(kernel_ps / quantum_ps, end_ps / quantum_ps);
      // The first read, and the last one before the deadline, reach the chip.
      EXPECT_EQ(skipped, skipping ? reads - poll.real_reads : 0u);
    }
}

// A poll for FIFO space sleeps until the command FIFO gives up an entry; a read at that very
// instant sees the entry gone, whichever of the host and the command processor the kernel runs
// first. Against the loop of every read, for read times that fall on the chip's cycles and off
// them (the bus clock chosen so that every read, or nearly none, lands on a core cycle).
TEST(HostPoll, AFifoSpacePollSleepsToTheEntryItWaitsFor) {
  for (const double bus_hz : {33.0e6, 25.0e6, 20.0e6}) {
    sc::TimingConfig cfg;
    cfg.bus.clock_hz = bus_hz;
    const PollRun every = poll_heavy_run(false, cfg, 300, 3), slept = poll_heavy_run(true, cfg, 300, 3);
    SCOPED_TRACE(bus_hz);
    ASSERT_GT(every.stats.fifo_polls, 10000u);
    EXPECT_GT(slept.skipped, every.stats.fifo_polls * 9 / 10);
    EXPECT_EQ(slept.stats.fifo_polls, every.stats.fifo_polls);
    EXPECT_EQ(slept.reads, every.reads);
    EXPECT_EQ(slept.bus_ps, every.bus_ps);
    EXPECT_EQ(slept.end_ps, every.end_ps);
    EXPECT_EQ(slept.counters, every.counters);
    EXPECT_EQ(slept.kernel_ps, every.kernel_ps);
    EXPECT_EQ(outside_polls(slept), outside_polls(every));
  }
}

// An upload issued as runs of words (Mmio::write_words, HostBus::write_words) is the upload of
// single writes: the same host time, bus time, writes, FIFO stalls and video memory, with
// clears between the runs keeping the FIFO full enough that the driver polls and the chip stalls.
TEST(Timing, WordRunsAreSingleWritesToTheChip) {
  struct Outcome {
    uint64_t host_ps = 0, bus_ps = 0, writes = 0, reads = 0;
    uint32_t stalls = 0, errors = 0;
    std::vector<uint32_t> mem;
  };
  auto run = [](bool runs) {
    Outcome o;
    test::BareChip b;
    b.run([&](sc::HostBus& bus) {
      platform::ApproxMmio mmio(bus, b.chip());
      driver::Registers regs(mmio);
      std::vector<uint32_t> words(3000);
      for (size_t i = 0; i < words.size(); ++i) words[i] = static_cast<uint32_t>(i * 2654435761u);
      for (int k = 0; k < 3; ++k) {
        const uint32_t at = 0x200000 + 0x4000 * static_cast<uint32_t>(k);
        if (runs) {
          regs.write_memory(at, words.data(), words.size());
        } else {
          for (size_t i = 0; i < words.size(); ++i) regs.write_memory(at + 4 * static_cast<uint32_t>(i), words[i]);
        }
        for (int c = 0; c < 3; ++c) regs.write(CMD_CLEAR, kClearAll);
      }
      // Straight through HostBus, with a failing word (past the aperture) in the run: it stops there.
      uint32_t tail[4] = {1, 2, 3, 4};
      const uint32_t end = MEMORY_BASE + MEMORY_SIZE - 8;
      if (runs) {
        tlm::tlm_response_status s = tlm::TLM_OK_RESPONSE;
        EXPECT_EQ(bus.write_words(end, tail, 4, s), 2u);
        EXPECT_EQ(s, tlm::TLM_ADDRESS_ERROR_RESPONSE);
      } else {
        for (uint32_t i = 0; i < 3; ++i) bus.write(end + 4 * i, tail[i]);
      }
      regs.wait_idle();
      o.stalls = bus.read32(FIFO_STALLS);
      o.errors = bus.read32(BUS_ERROR_COUNT);
      for (uint32_t a = 0x200000; a < 0x20C000 + 12000; a += 4) o.mem.push_back(bus.read32(MEMORY_BASE + a));
      o.host_ps = bus.now_ps();
      o.bus_ps = bus.bus_ps();
      o.writes = bus.writes();
      o.reads = bus.reads();
    });
    return o;
  };
  const Outcome single = run(false), runs = run(true);
  EXPECT_EQ(single.host_ps, runs.host_ps);
  EXPECT_EQ(single.bus_ps, runs.bus_ps);
  EXPECT_EQ(single.writes, runs.writes);
  EXPECT_EQ(single.reads, runs.reads);
  EXPECT_EQ(single.stalls, runs.stalls);
  EXPECT_EQ(single.errors, runs.errors);
  EXPECT_TRUE(single.mem == runs.mem);
}

// The quantum keeper's arithmetic for a run of skipped reads in closed form (PollReads::advance)
// against its read-by-read definition (PollReads::step), on random keeper states, read costs,
// quanta (zero, shorter and longer than a read) and run lengths.
TEST(Timing, PollReadsAdvanceAsTheyStep) {
  std::mt19937_64 rng(0x5eed);
  auto below = [&](uint64_t n) { return n ? rng() % n : 0; };
  for (int c = 0; c < 50000; ++c) {
    const uint64_t quantum = c % 7 == 0 ? 0 : 1 + below(c % 3 == 0 ? 400'000 : 3'000'000);
    const uint64_t cost = 1 + below(c % 5 == 0 ? 5'000'000 : 300'000);
    sc::PollReads a;
    a.at = below(uint64_t{1} << 40);
    a.local = below(2 * (quantum + cost));
    // The keeper's sync point: a multiple of the quantum above some earlier time, or anything.
    a.sync_at = quantum && c % 2 ? (a.at / quantum + below(3)) * quantum : a.at + below(2 * (quantum + cost) + 1);
    const uint64_t n = c % 101 == 0 ? below(100'000) : below(40);
    sc::PollReads b = a;
    for (uint64_t i = 0; i < n; ++i) b.step(cost, quantum);
    sc::PollReads f = a;
    f.advance(n, cost, quantum);
    ASSERT_EQ(f.at, b.at) << "case " << c << " n " << n;
    ASSERT_EQ(f.local, b.local) << "case " << c;
    ASSERT_EQ(f.sync_at, b.sync_at) << "case " << c;
  }
}
