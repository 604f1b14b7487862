#include "sim/capture/capture.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "rg1/regs.h"
#include "sim/input/input_file.h"
#include "sim/input/limits.h"
#include "rtl_model/regs/reg_info.h"

namespace rg1::capture {

namespace {

constexpr char kMagic[8] = {'R', 'G', '1', 'C', 'A', 'P', '\r', '\n'};
constexpr char kTrailer[4] = {'E', 'N', 'D', '!'};
constexpr uint32_t kVersion = 1;
constexpr size_t kHeaderBytes = 24, kRecordBytes = 20, kTrailerBytes = 16;

void put32(std::string& b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void put64(std::string& b, uint64_t v) {
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
uint32_t get32(const unsigned char* p) {
  return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}
uint64_t get64(const unsigned char* p) { return uint64_t{get32(p)} | uint64_t{get32(p + 4)} << 32; }

uint32_t fnv1a(const unsigned char* p, size_t n) {
  uint32_t h = 2166136261u;
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 16777619u;
  return h;
}

std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", v);
  return b;
}

}  // namespace

void write_capture(const std::string& path, const Capture& c) {
  std::string b(kMagic, sizeof kMagic);
  put32(b, kVersion);
  put32(b, c.memory_bytes);
  put32(b, 0);
  put32(b, 0);
  for (const Record& r : c.records) {
    b.push_back(static_cast<char>(r.op));
    b.append(3, '\0');
    put32(b, r.addr);
    put32(b, r.data);
    put64(b, r.time_ps);
  }
  const uint32_t hash = fnv1a(reinterpret_cast<const unsigned char*>(b.data()), b.size());
  b.append(kTrailer, sizeof kTrailer);
  put64(b, c.records.size());
  put32(b, hash);
  std::ofstream f(path, std::ios::binary);
  f.write(b.data(), static_cast<std::streamsize>(b.size()));
  if (!f) throw CaptureError(path + ": cannot write the capture");
}

Capture read_capture(const std::string& path) {
  const input::FileText file = input::read_file(path, limits::kMaxCaptureFileBytes, "capture");
  if (!file.error.empty()) throw CaptureError(path + ": cannot open the capture: " + file.error);
  return parse_capture(file.bytes, path);
}

Capture parse_capture(const std::string& b, const std::string& path) {
  const auto* p = reinterpret_cast<const unsigned char*>(b.data());
  if (b.size() < sizeof kMagic || std::memcmp(p, kMagic, sizeof kMagic) != 0)
    throw CaptureError(path + ": not an RG-1 capture (bad magic)");
  if (b.size() < kHeaderBytes + kTrailerBytes) throw CaptureError(path + ": truncated capture (no room for header and trailer)");
  const uint32_t version = get32(p + 8);
  if (version != kVersion) throw CaptureError(path + ": capture version " + std::to_string(version) + ", this tool reads version 1");
  const size_t body = b.size() - kHeaderBytes - kTrailerBytes;
  const unsigned char* t = p + b.size() - kTrailerBytes;
  if (body % kRecordBytes != 0 || std::memcmp(t, kTrailer, sizeof kTrailer) != 0)
    throw CaptureError(path + ": truncated capture (the trailer is missing; was the run interrupted?)");
  const uint64_t count = get64(t + 4);
  if (count != body / kRecordBytes)
    throw CaptureError(path + ": capture says " + std::to_string(count) + " records, the file holds " + std::to_string(body / kRecordBytes));
  if (get32(t + 12) != fnv1a(p, kHeaderBytes + body)) throw CaptureError(path + ": capture is corrupt (hash mismatch)");
  Capture c;
  c.memory_bytes = get32(p + 12);
  if (c.memory_bytes == 0 || c.memory_bytes > limits::kMaxMemoryBytes)
    throw CaptureError(path + ": capture names a board with " + std::to_string(c.memory_bytes) + " bytes of memory (1.." +
                       std::to_string(limits::kMaxMemoryMib) + " MiB)");
  // Fields documented as 0 are checked, so a later version that gives them a meaning cannot be
  // misread by this one.
  if (get32(p + 16) != 0) throw CaptureError(path + ": header flags are " + hex(get32(p + 16)) + "; version 1 defines none (0)");
  if (get32(p + 20) != 0) throw CaptureError(path + ": header reserved word is " + hex(get32(p + 20)) + ", must be 0");
  c.records.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    const unsigned char* r = p + kHeaderBytes + i * kRecordBytes;
    if (r[0] != static_cast<uint8_t>(Op::Write) && r[0] != static_cast<uint8_t>(Op::Read))
      throw CaptureError(path + ": record " + std::to_string(i) + " has unknown op " + std::to_string(r[0]));
    if (r[1] != 0 || r[2] != 0 || r[3] != 0)
      throw CaptureError(path + ": record " + std::to_string(i) + " has non-zero padding bytes (must be 0)");
    c.records.push_back({static_cast<Op>(r[0]), get32(r + 4), get32(r + 8), get64(r + 12)});
  }
  return c;
}

Recorder::Recorder(driver::Mmio& inner, Capture& out, std::function<uint64_t()> now_ps)
    : inner_(inner), out_(out), now_(std::move(now_ps)) {}

driver::BusResult Recorder::write(uint32_t addr, uint32_t data) {
  out_.records.push_back({Op::Write, addr, data, now_ ? now_() : 0});
  return inner_.write(addr, data);
}

driver::BusResult Recorder::read(uint32_t addr, uint32_t& data) {
  const uint64_t t = now_ ? now_() : 0;
  const driver::BusResult s = inner_.read(addr, data);
  out_.records.push_back({Op::Read, addr, data, t});
  return s;
}

ReplayMismatch::ReplayMismatch(size_t i, const Record& r, uint64_t g, bool time_mismatch)
    : std::runtime_error("replay diverged at " + describe(i, r) +
                         (time_mismatch ? ": the access happened at t=" + std::to_string(g) + " ps"
                                        : ": the chip returned " + hex(static_cast<uint32_t>(g)))),
      index(i), expected(r), got(g), timing(time_mismatch) {}

ReplayStats replay(const Capture& c, driver::Mmio& bus, const std::function<void()>& on_swap,
                   const std::function<uint64_t()>& now_ps) {
  ReplayStats st;
  for (size_t i = 0; i < c.records.size(); ++i) {
    const Record& r = c.records[i];
    if (now_ps) {
      const uint64_t t = now_ps();
      if (t != r.time_ps) throw ReplayMismatch(i, r, t, true);
    }
    if (r.op == Op::Write) {
      // The recorded stream may hold refused accesses (a fuzzed or faulty client): they are
      // replayed as they were, and a refused read is compared like any other.
      (void)bus.write(r.addr, r.data);
      ++st.writes;
      if (r.addr == regs::CMD_SWAP) {
        ++st.swaps;
        if (on_swap) on_swap();
      }
    } else {
      uint32_t v = 0;
      (void)bus.read(r.addr, v);
      ++st.reads;
      if (v != r.data) throw ReplayMismatch(i, r, v);
    }
  }
  return st;
}

std::string describe(size_t index, const Record& r) {
  std::ostringstream o;
  char t[32];
  std::snprintf(t, sizeof t, "t=%.6fus", static_cast<double>(r.time_ps) * 1e-6);
  o << "#" << index << " " << t << (r.op == Op::Write ? " W " : " R ");
  if (r.addr >= regs::MEMORY_BASE && r.addr - regs::MEMORY_BASE < regs::MEMORY_SIZE) {
    o << "MEM[" << hex(r.addr - regs::MEMORY_BASE) << "]";
  } else if (const regs::RegInfo* info = regs::find_register(r.addr)) {
    o << info->name;
  } else {
    o << "UNMAPPED[" << hex(r.addr) << "]";
  }
  o << (r.op == Op::Write ? " = " : " -> ") << hex(r.data);
  const regs::RegInfo* info = regs::find_register(r.addr);
  if (info && info->is_float) {
    float f;
    std::memcpy(&f, &r.data, 4);
    o << " (" << f << ")";
  } else if (info && info->field_count > 0) {
    o << " (";
    for (uint32_t k = 0; k < info->field_count; ++k) {
      const regs::FieldInfo& fi = info->fields[k];
      const uint32_t mask = fi.width >= 32 ? 0xFFFFFFFFu : ((1u << fi.width) - 1u);
      o << (k ? " " : "") << fi.name << "=" << ((r.data >> fi.shift) & mask);
    }
    o << ")";
  }
  return o.str();
}

}  // namespace rg1::capture
