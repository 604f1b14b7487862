// Driver: shadowed state, FIFO flow control, memory layout and its refusals, readback.
#include <map>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "driver/device.h"
#include "rtl_model/chip/functional_chip.h"
#include "sim/render/functional_bus.h"

using namespace rg1;
using namespace rg1::regs;

namespace {

// A bus that records writes and answers STATUS with a scripted FIFO free count.
class FakeBus final : public driver::Mmio {
 public:
  std::vector<std::pair<uint32_t, uint32_t>> writes;
  std::vector<uint32_t> free_answers;  // consumed by STATUS reads; 512 once exhausted
  int status_reads = 0;
  driver::BusResult write(uint32_t a, uint32_t d) override {
    writes.emplace_back(a, d);
    return driver::BusResult::kOk;
  }
  driver::BusResult read(uint32_t a, uint32_t& v) override {
    v = 0;
    if (a == ID) v = ID_RESET;
    if (a == STATUS) {
      const uint32_t f = status_reads < static_cast<int>(free_answers.size()) ? free_answers[static_cast<size_t>(status_reads)] : 512;
      ++status_reads;
      v = status::FIFO_FREE.put(f);
    }
    return driver::BusResult::kOk;
  }
  bool wait_interrupt(uint64_t) override { return false; }
  int count(uint32_t addr) const {
    int n = 0;
    for (const auto& w : writes) n += w.first == addr;
    return n;
  }
};

}  // namespace

TEST(Driver, RefusesAnEmptyBus) {
  class Nothing final : public driver::Mmio {
    driver::BusResult write(uint32_t, uint32_t) override { return driver::BusResult::kBusError; }
    driver::BusResult read(uint32_t, uint32_t& v) override {
      v = 0xFFFFFFFFu;
      return driver::BusResult::kBusError;
    }
    bool wait_interrupt(uint64_t) override { return false; }
  } nothing;
  EXPECT_THROW(driver::Device(nothing, 1u << 20), driver::DriverError);
}

TEST(Driver, UnchangedStateIsNotWrittenTwice) {
  FakeBus bus;
  driver::Device dev(bus, 4u << 20);
  driver::Material m;
  dev.set_material(m);
  const size_t after_first = bus.writes.size();
  dev.set_material(m);
  EXPECT_EQ(bus.writes.size(), after_first);
  EXPECT_EQ(dev.stats().writes_skipped, 13u);
  m.diffuse[1] = 0.5f;
  dev.set_material(m);
  EXPECT_EQ(bus.writes.size(), after_first + 1);
  EXPECT_EQ(bus.writes.back().first, MAT_DIFFUSE + 4);
  // Commands are never shadowed.
  dev.fence();
  dev.fence();
  EXPECT_EQ(bus.count(CMD_FENCE), 2);
}

TEST(Driver, DisabledUnitsParametersAreNotWritten) {
  FakeBus bus;
  driver::Device dev(bus, 4u << 20);
  driver::FogState off;
  off.start = 5;
  dev.set_fog(off);
  EXPECT_EQ(bus.count(FOG_START), 0);
  EXPECT_EQ(bus.count(FOG_CTRL), 1);
}

TEST(Driver, FifoFlowControlPollsOnlyWhenCreditsRunOut) {
  FakeBus bus;
  bus.free_answers = {3, 0, 0, 500};  // the chip drains slowly at first
  driver::Device dev(bus, 4u << 20);
  for (uint32_t i = 0; i < 10; ++i) dev.fence();
  // 3 credits, then two polls that find the FIFO full, then 500: four polls in all.
  EXPECT_EQ(bus.status_reads, 4);
  EXPECT_EQ(dev.stats().fifo_polls, 4u);
  EXPECT_EQ(bus.count(CMD_FENCE), 10);
}

TEST(Driver, FramebufferThatDoesNotFitIsRefused) {
  FakeBus bus;
  driver::Device dev(bus, 4u << 20);
  driver::FramebufferConfig fb;
  fb.aa = driver::Aa::GRID2X2;  // 4 samples of colour and depth: about 7.4 MiB
  try {
    dev.configure(fb);
    FAIL();
  } catch (const driver::DriverError& e) {
    EXPECT_NE(std::string(e.what()).find("out of video memory"), std::string::npos) << e.what();
  }
  driver::Device big(bus, 16u << 20);
  EXPECT_NO_THROW(big.configure(fb));
  fb.width = 0;
  EXPECT_THROW(big.configure(fb), driver::DriverError);
  fb.width = 640;
  fb.aa = driver::Aa::RANDOM;  // needs a jitter table
  EXPECT_THROW(big.configure(fb), driver::DriverError);
}

TEST(Driver, MeshUploadChecksIndicesAndUsesSmallIndices) {
  FakeBus bus;
  driver::Device dev(bus, 4u << 20);
  dev.configure({});
  EXPECT_THROW(dev.upload_mesh(std::vector<float>(12, 0.0f), {0, 1, 2}), driver::DriverError);
  const driver::MeshBuffer m = dev.upload_mesh(std::vector<float>(18, 0.0f), {0, 1, 2});
  EXPECT_FALSE(m.u32);
  EXPECT_EQ(m.index_count, 3u);
  EXPECT_EQ(m.vb % 64, 0u);
}

TEST(Driver, NormalMatrix) {
  // The inverse transpose keeps normals perpendicular under a non-uniform scale.
  const glm::dmat4 mv = glm::scale(glm::dmat4(1.0), glm::dvec3(4, 1, 1));
  const glm::dmat3 nm = glm::inverseTranspose(glm::dmat3(mv));
  float out[9];
  driver::to_row_major(glm::value_ptr(nm), 3, out);
  EXPECT_FLOAT_EQ(out[0], 0.25f);
  EXPECT_FLOAT_EQ(out[4], 1.0f);
  // to_row_major transposes GLM's column-major storage.
  const glm::dmat4 t = glm::translate(glm::dmat4(1.0), glm::dvec3(7, 8, 9));
  float m[16];
  driver::to_row_major(glm::value_ptr(t), 4, m);
  EXPECT_FLOAT_EQ(m[3], 7.0f);
  EXPECT_FLOAT_EQ(m[7], 8.0f);
}

TEST(Driver, ReadFrontBufferThroughTheAperture) {
  chip::FunctionalChip chip;
  render::FunctionalBus bus(chip);
  driver::Device dev(bus, 4u << 20);
  driver::FramebufferConfig fb;
  fb.width = 32;
  fb.height = 8;
  dev.configure(fb);
  dev.clear(true, true, 0xFF203040u, 0xFFFF);
  dev.swap(0);
  const std::vector<uint8_t> px = dev.read_front_buffer();
  int w = 0, h = 0;
  EXPECT_EQ(px, chip.capture_front(w, h));
  EXPECT_EQ(px[0], 0x40);
  EXPECT_EQ(px[1], 0x30);
  EXPECT_EQ(px[2], 0x20);
}

namespace {
// Every access in order (reads too), with a scripted FIFO and a word that fails.
class TraceBus final : public driver::Mmio {
 public:
  struct Access {
    bool write;
    uint32_t addr, data;
    bool operator==(const Access& o) const { return write == o.write && addr == o.addr && data == o.data; }
  };
  std::vector<Access> log;
  std::vector<uint32_t> free_answers;
  size_t status_reads = 0;
  uint32_t fail_addr = 0;  // a write there ends kBusError
  driver::BusResult write(uint32_t a, uint32_t d) override {
    log.push_back({true, a, d});
    return a == fail_addr ? driver::BusResult::kBusError : driver::BusResult::kOk;
  }
  driver::BusResult read(uint32_t a, uint32_t& v) override {
    log.push_back({false, a, 0});
    v = a == ID ? ID_RESET : 0;
    if (a == STATUS) {
      const uint32_t f = status_reads < free_answers.size() ? free_answers[status_reads] : 512;
      ++status_reads;
      v = status::FIFO_FREE.put(f);
    }
    return driver::BusResult::kOk;
  }
  bool wait_interrupt(uint64_t) override { return false; }
};
}  // namespace

// Registers::write_memory of an array is write_memory of each word: the same accesses, polls,
// credits and counts, on random lengths, offsets and FIFO answers, and at a failing word.
TEST(Driver, MemoryWordRunsAreSingleWrites) {
  std::mt19937 rng(7);
  for (int round = 0; round < 300; ++round) {
    const size_t n = rng() % 1500;
    const uint32_t offset = 4 * (rng() % 4096);
    std::vector<uint32_t> words(n);
    for (uint32_t& w : words) w = static_cast<uint32_t>(rng());
    std::vector<uint32_t> answers(rng() % 8);
    for (uint32_t& a : answers) a = rng() % 3 == 0 ? 0 : 1 + rng() % 600 % 512;
    const uint32_t fail = round % 5 == 4 && n > 0 ? MEMORY_BASE + offset + 4 * static_cast<uint32_t>(rng() % n) : 0;
    TraceBus a, b;
    a.free_answers = b.free_answers = answers;
    a.fail_addr = b.fail_addr = fail;
    driver::Registers ra(a, 1'000'000), rb(b, 1'000'000);
    bool threw_a = false, threw_b = false;
    try {
      for (size_t i = 0; i < n; ++i) ra.write_memory(offset + 4 * static_cast<uint32_t>(i), words[i]);
    } catch (const driver::BusFault&) {
      threw_a = true;
    } catch (const driver::DriverError&) {
      threw_a = true;  // a watchdog after FIFO answers of 0 (no time: the poll gives up)
    }
    try {
      rb.write_memory(offset, words.data(), words.size());
    } catch (const driver::BusFault&) {
      threw_b = true;
    } catch (const driver::DriverError&) {
      threw_b = true;
    }
    ASSERT_EQ(threw_a, threw_b) << round;
    ASSERT_EQ(a.log, b.log) << round;
    EXPECT_EQ(ra.fifo_credits(), rb.fifo_credits()) << round;
    EXPECT_EQ(ra.stats().writes, rb.stats().writes) << round;
    EXPECT_EQ(ra.stats().reads, rb.stats().reads) << round;
    EXPECT_EQ(ra.stats().fifo_polls, rb.stats().fifo_polls) << round;
  }
  // Past the aperture: the words before it are written, then it throws, as word by word.
  TraceBus a, b;
  driver::Registers ra(a), rb(b);
  const std::vector<uint32_t> words = {1, 2, 3, 4};
  for (size_t i = 0; i < words.size(); ++i) {
    try {
      ra.write_memory(MEMORY_SIZE - 8 + 4 * static_cast<uint32_t>(i), words[i]);
    } catch (const driver::DriverError&) {
      break;
    }
  }
  EXPECT_THROW(rb.write_memory(MEMORY_SIZE - 8, words.data(), words.size()), driver::DriverError);
  EXPECT_EQ(a.log, b.log);
}
