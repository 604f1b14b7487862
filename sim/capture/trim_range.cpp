#include "sim/capture/trim_range.h"

#include <cstring>
#include <vector>

#include "platform/functional_board.h"
#include "rg1/regs.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/regs/reg_info.h"

namespace rg1::capture {

namespace {

using namespace rg1::regs;

constexpr uint32_t kFifoEntries = 512;

bool is_command(uint32_t addr) { return addr == CMD_CLEAR || addr == CMD_DRAW || addr == CMD_SWAP || addr == CMD_FENCE; }

// The state the prologue must reproduce.
struct ChipState {
  std::vector<uint32_t> regs;    // by address / 4, FIFO-path state registers
  std::vector<uint8_t> memory;
  uint32_t front = 0, fence = 0, int_enable = 0;
};

ChipState state_of(chip::FunctionalChip& chip, driver::Mmio& bus) {
  ChipState s;
  s.regs.assign(MEMORY_BASE / 4, 0);
  for (uint32_t i = 0; i < kRegTableSize; ++i) {
    const RegInfo& r = kRegTable[i];
    if (r.path == Path::kFifo && !is_command(r.addr)) s.regs[r.addr / 4] = chip.processor().reg(r.addr);
  }
  const core::VideoMemory& m = chip.processor().memory();
  s.memory.assign(m.raw(0), m.raw(0) + m.size());
  s.front = chip.processor().front_buffer();
  (void)bus.read(FENCE_DONE, s.fence);
  (void)bus.read(INT_ENABLE, s.int_enable);
  return s;
}

// Writes with the FIFO credit kept: a STATUS read before every kFifoEntries FIFO writes.
class PrologueWriter {
 public:
  explicit PrologueWriter(std::vector<Record>& out) : out_(out) {}
  void write(uint32_t addr, uint32_t data) {
    const regs::RegInfo* r = addr >= MEMORY_BASE ? nullptr : find_register(addr);
    if (r == nullptr || r->path == Path::kFifo) {
      if (fifo_writes_ % kFifoEntries == 0) out_.emplace_back(Op::Read, STATUS, 0, 0);
      ++fifo_writes_;
    }
    out_.emplace_back(Op::Write, addr, data, 0);
  }

 private:
  std::vector<Record>& out_;
  uint64_t fifo_writes_ = 0;
};

std::vector<Record> prologue_for(const ChipState& s) {
  std::vector<Record> p;
  PrologueWriter w(p);
  const uint32_t no_aa = (s.regs[FB_FORMAT / 4] & ~fb_format::AA.mask()) | fb_format::AA.put(static_cast<uint32_t>(fb_format::Aa::NONE));
  for (uint32_t i = 0; i < kRegTableSize; ++i) {
    const RegInfo& r = kRegTable[i];
    if (r.path != Path::kFifo || is_command(r.addr)) continue;
    const uint32_t v = r.addr == FB_FORMAT ? no_aa : s.regs[r.addr / 4];
    // A register still at its reset value is as a fresh chip has it (and FB_SIZE's 0 would be
    // refused by its nonzero rule).
    if (v != r.reset) w.write(r.addr, v);
  }
  for (uint32_t k = 0; k < s.front; ++k) w.write(CMD_SWAP, 0);
  for (size_t a = 0; a + 4 <= s.memory.size(); a += 4) {
    uint32_t v;
    std::memcpy(&v, s.memory.data() + a, 4);
    if (v != 0) w.write(MEMORY_BASE + static_cast<uint32_t>(a), v);
  }
  w.write(FB_FORMAT, s.regs[FB_FORMAT / 4]);
  w.write(CMD_FENCE, s.fence);
  w.write(INT_ENABLE, s.int_enable);
  w.write(COUNTER_RESET, 0);
  return p;
}

// Runs the prologue on a fresh chip, filling in what its reads return; throws unless the chip
// then holds `want`.
void check_prologue(std::vector<Record>& prologue, const ChipState& want, uint32_t memory_bytes, uint32_t vertex_cache,
                    const std::string& path) {
  chip::FunctionalChip chip({memory_bytes, 0, vertex_cache});
  platform::FunctionalMmio bus(chip);
  for (size_t i = 0; i < prologue.size(); ++i) {
    Record& r = prologue[i];
    const driver::BusResult res = r.op == Op::Write ? bus.write(r.addr, r.data) : bus.read(r.addr, r.data);
    r.result = static_cast<uint8_t>(res);
    if (res != driver::BusResult::kOk)
      throw CaptureError(path + ": the trimmed capture's set-up was refused by the chip at its record " + std::to_string(i) +
                         ": " + describe(i, r));
  }
  const ChipState got = state_of(chip, bus);
  auto differs = [&](const char* what) {
    throw CaptureError(path + ": the trimmed capture's set-up does not reproduce the chip's " + what +
                       " at the range start (a register or command the prologue does not know)");
  };
  if (got.regs != want.regs) differs("registers");
  if (got.memory != want.memory) differs("video memory");
  if (got.front != want.front) differs("buffer on display");
  if (got.fence != want.fence || got.int_enable != want.int_enable) differs("fence or interrupt enable");
}

uint32_t config_u32(const Capture& c, const char* key, uint32_t fallback) {
  const auto it = c.config.find(key);
  return it != c.config.end() && it->is_number_unsigned() ? it->get<uint32_t>() : fallback;
}

}  // namespace

Capture trim_range(const Capture& c, size_t begin, size_t end, const std::string& path) {
  if (end > c.records.size())
    throw CaptureError(path + ": the range ends after record " + std::to_string(end) + ", the capture holds " +
                       std::to_string(c.records.size()));
  if (begin > end)
    throw CaptureError(path + ": the range starts after record " + std::to_string(begin) + " but ends after record " +
                       std::to_string(end) + ": its start must come first");
  if (begin == 0) return trim(c, end);
  if (prologue_records(c) > 0)
    throw CaptureError(path + ": is itself trimmed from the middle of a capture; trim the original instead");
  const uint32_t vertex_cache = config_u32(c, "vertex_cache_entries", 16);
  chip::FunctionalChip chip({c.memory_bytes, 0, vertex_cache});
  platform::FunctionalMmio bus(chip);
  ReplayOptions ro;
  ro.end = begin;
  ro.strict = false;  // the functional chip answers time's registers otherwise than a timed capture
  replay(c, bus, ro);
  const ChipState at = state_of(chip, bus);
  std::vector<Record> prologue = prologue_for(at);
  check_prologue(prologue, at, c.memory_bytes, vertex_cache, path);

  Capture t = c;
  t.records = std::move(prologue);
  const size_t n = t.records.size();
  t.records.insert(t.records.end(), c.records.begin() + static_cast<std::ptrdiff_t>(begin),
                   c.records.begin() + static_cast<std::ptrdiff_t>(end));
  t.trimmed = {{"from", begin}, {"to", end}, {"of", c.records.size()}, {"prologue", n}};
  return t;
}

size_t prologue_records(const Capture& c) {
  return c.trimmed.is_object() ? c.trimmed.value("prologue", size_t{0}) : 0;
}

}  // namespace rg1::capture
