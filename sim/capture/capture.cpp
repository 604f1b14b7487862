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
constexpr size_t kFixedHeaderBytes = 24, kRecordBytes = 20, kTrailerBytes = 16;
// Version 3's repeat record (in the file only; read back as the reads it stands for).
constexpr uint8_t kRepeatOp = 5;
// What a file's repeat records may expand to: a damaged count must not ask for gigabytes.
constexpr size_t kMaxRecords = size_t{1} << 25;
constexpr size_t kMaxListed = 8;  // differences and refused accesses a replay lists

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

// "file: offset N: what".
[[noreturn]] void bad(const std::string& path, size_t offset, const std::string& what) {
  throw CaptureError(path + ": offset " + std::to_string(offset) + ": " + what);
}

bool in_memory(uint32_t addr) { return addr >= regs::MEMORY_BASE && addr - regs::MEMORY_BASE < regs::MEMORY_SIZE; }

const char* result_name(uint8_t r) {
  switch (static_cast<driver::BusResult>(r)) {
    case driver::BusResult::kOk: return "ok";
    case driver::BusResult::kBusError: return "bus error";
    case driver::BusResult::kBadValue: return "bad value";
  }
  return "?";
}

std::string header_json(const Capture& c) {
  nlohmann::json j = {{"rg1_version", c.rg1_version.empty() ? std::string(tool_version()) : c.rg1_version},
                      {"fidelity", c.fidelity},
                      {"config", c.config}};
  if (!c.trimmed.is_null()) j["trimmed"] = c.trimmed;
  return j.dump();
}

}  // namespace

const char* tool_version() { return RG1_VERSION; }

namespace {

// How many records after records[i] repeat it as one run: reads of the same address that
// returned the same value with the same bus result, each the same step after the one before
// (a step that fits the repeat record's 32 bits).
size_t same_read_run(const std::vector<Record>& v, size_t i) {
  const Record& r = v[i];
  if (r.op != Op::Read || i + 1 >= v.size()) return 0;
  const Record& q = v[i + 1];
  if (q.op != Op::Read || q.addr != r.addr || q.data != r.data || q.result != r.result || q.time_ps < r.time_ps ||
      q.time_ps - r.time_ps > 0xFFFFFFFFu)
    return 0;
  const uint64_t step = q.time_ps - r.time_ps;
  size_t n = 1;
  while (i + n + 1 < v.size() && n < 0xFFFFFFFFu) {
    const Record& x = v[i + n + 1];
    if (x.op != Op::Read || x.addr != r.addr || x.data != r.data || x.result != r.result || x.time_ps != r.time_ps + step * (n + 1))
      break;
    ++n;
  }
  return n;
}

}  // namespace

std::string serialize_capture(const Capture& c) {
  const std::string meta = header_json(c);
  if (meta.size() > kMaxHeaderJsonBytes) throw CaptureError("the capture header's configuration is longer than 64 KiB");
  std::string b(kMagic, sizeof kMagic);
  put32(b, kFormatVersion);
  put32(b, c.memory_bytes);
  put32(b, 0);
  put32(b, static_cast<uint32_t>(meta.size()));
  b += meta;
  auto put_record = [&b](uint8_t op, uint8_t result, uint32_t addr, uint32_t data, uint64_t time_ps) {
    b.push_back(static_cast<char>(op));
    b.push_back(static_cast<char>(result));
    b.append(2, '\0');
    put32(b, addr);
    put32(b, data);
    put64(b, time_ps);
  };
  uint64_t written = 0;
  for (size_t i = 0; i < c.records.size(); ++i) {
    const Record& r = c.records[i];
    put_record(static_cast<uint8_t>(r.op), r.result, r.addr, r.data, r.time_ps);
    ++written;
    // A run of reads that returned the same (FIFO-credit polls of STATUS), evenly spaced in
    // time, is one read and a repeat record.
    const size_t n = same_read_run(c.records, i);
    if (n >= 2) {
      put_record(kRepeatOp, 0, static_cast<uint32_t>(n), static_cast<uint32_t>(c.records[i + 1].time_ps - r.time_ps), 0);
      ++written;
      i += n;
    }
  }
  const uint32_t hash = fnv1a(reinterpret_cast<const unsigned char*>(b.data()), b.size());
  b.append(kTrailer, sizeof kTrailer);
  put64(b, written);
  put32(b, hash);
  return b;
}

void write_capture(const std::string& path, const Capture& c) {
  std::string b;
  try {
    b = serialize_capture(c);
  } catch (const CaptureError& e) {
    throw CaptureError(path + ": " + e.what());
  }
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
  if (b.size() < sizeof kMagic || std::memcmp(p, kMagic, sizeof kMagic) != 0) bad(path, 0, "not an RG-1 capture (bad magic)");
  if (b.size() < kFixedHeaderBytes) bad(path, b.size(), "truncated capture (the header is cut short)");
  const uint32_t version = get32(p + 8);
  if (version == 1)
    bad(path, 8, "capture format version 1, from an rg1 before the header named the fidelity and chip it was made on; "
                 "this rg1 reads versions 2 and 3: record it again with rg1 render --capture");
  if (version != 2 && version != kFormatVersion)
    bad(path, 8, "capture format version " + std::to_string(version) + ", this rg1 reads versions 2 and " + std::to_string(kFormatVersion) +
                     " (a newer rg1 wrote it)");
  Capture c;
  c.memory_bytes = get32(p + 12);
  if (c.memory_bytes == 0 || c.memory_bytes > limits::kMaxMemoryBytes)
    bad(path, 12, "capture names a board with " + std::to_string(c.memory_bytes) + " bytes of memory (1.." +
                      std::to_string(limits::kMaxMemoryMib) + " MiB)");
  // Fields documented as 0 are checked, so a later version that gives them a meaning cannot be
  // misread by this one.
  if (get32(p + 16) != 0) bad(path, 16, "header flags are " + hex(get32(p + 16)) + "; version " + std::to_string(version) + " defines none (0)");
  const uint32_t meta_bytes = get32(p + 20);
  if (meta_bytes > kMaxHeaderJsonBytes)
    bad(path, 20, "header configuration of " + std::to_string(meta_bytes) + " bytes (at most " + std::to_string(kMaxHeaderJsonBytes) + ")");
  const size_t header_bytes = kFixedHeaderBytes + meta_bytes;
  if (b.size() < header_bytes + kTrailerBytes)
    bad(path, b.size(), "truncated capture (no room for the header's " + std::to_string(meta_bytes) + " bytes of configuration and the trailer)");
  const size_t body = b.size() - header_bytes - kTrailerBytes;
  const size_t trailer_at = b.size() - kTrailerBytes;
  const unsigned char* t = p + trailer_at;
  if (body % kRecordBytes != 0 || std::memcmp(t, kTrailer, sizeof kTrailer) != 0)
    bad(path, trailer_at, "truncated capture (the trailer is missing; was the run interrupted?)");
  const uint64_t count = get64(t + 4);
  if (count != body / kRecordBytes)
    bad(path, trailer_at + 4, "capture says " + std::to_string(count) + " records, the file holds " + std::to_string(body / kRecordBytes));
  if (get32(t + 12) != fnv1a(p, header_bytes + body)) bad(path, trailer_at + 12, "capture is corrupt (hash mismatch)");

  nlohmann::json meta;
  try {
    meta = nlohmann::json::parse(b.begin() + static_cast<std::ptrdiff_t>(kFixedHeaderBytes),
                                 b.begin() + static_cast<std::ptrdiff_t>(header_bytes));
  } catch (const nlohmann::json::parse_error& e) {
    bad(path, kFixedHeaderBytes + (e.byte > 0 ? e.byte - 1 : 0), "the header's configuration is not JSON");
  }
  if (!meta.is_object()) bad(path, kFixedHeaderBytes, "the header's configuration is not a JSON object");
  auto text = [&](const char* key) {
    const auto it = meta.find(key);
    if (it == meta.end() || !it->is_string()) bad(path, kFixedHeaderBytes, std::string("the header has no \"") + key + "\" string");
    return it->get<std::string>();
  };
  c.rg1_version = text("rg1_version");
  c.fidelity = text("fidelity");
  if (c.fidelity != "functional" && c.fidelity != "approx" && c.fidelity != "rtl")
    bad(path, kFixedHeaderBytes, "the header names fidelity \"" + c.fidelity + "\" (functional, approx, rtl)");
  const auto cfg = meta.find("config");
  if (cfg == meta.end() || !cfg->is_object()) bad(path, kFixedHeaderBytes, "the header has no \"config\" object");
  for (const auto& [k, v] : cfg->items())
    if (!v.is_number() && !v.is_array() && !v.is_string())
      bad(path, kFixedHeaderBytes, "the header's config value \"" + k + "\" is not a number, string or list");
  c.config = *cfg;
  const auto trimmed = meta.find("trimmed");
  if (trimmed != meta.end()) {
    if (!trimmed->is_object() || !trimmed->contains("prologue") || !(*trimmed)["prologue"].is_number_unsigned())
      bad(path, kFixedHeaderBytes, "the header's \"trimmed\" is not an object with a \"prologue\" record count within the capture");
    c.trimmed = *trimmed;
  }

  // What the repeat records unfold to, before anything is allocated for it.
  size_t total = count;
  for (size_t i = 0; version >= 3 && i < count; ++i) {
    const unsigned char* r = p + header_bytes + i * kRecordBytes;
    if (r[0] != kRepeatOp) continue;
    const uint32_t n = get32(r + 4);
    if (n >= 2) total += n - 1;  // the repeat record itself becomes n reads (a smaller n is refused below)
    if (total > kMaxRecords)
      bad(path, header_bytes + i * kRecordBytes + 4, "record " + std::to_string(i) + " repeats the read " + std::to_string(get32(r + 4)) +
                                                         " times: the capture would hold more than " + std::to_string(kMaxRecords) + " records");
  }
  c.records.reserve(total);
  for (size_t i = 0; i < count; ++i) {
    const size_t at = header_bytes + i * kRecordBytes;
    const unsigned char* r = p + at;
    const std::string rec = "record " + std::to_string(i);
    if (r[0] == kRepeatOp && version >= 3) {
      const uint32_t n = get32(r + 4), step = get32(r + 8);
      if (c.records.empty() || c.records.back().op != Op::Read) bad(path, at, rec + " repeats a record that is not a read");
      if (n < 2) bad(path, at + 4, rec + " repeats the read " + std::to_string(n) + " times (a run is at least 2)");
      if (r[1] != 0 || r[2] != 0 || r[3] != 0 || get64(r + 12) != 0) bad(path, at + 1, rec + " is a repeat with non-zero reserved bytes");
      if (c.records.size() + n > kMaxRecords)
        bad(path, at + 4, rec + " repeats the read " + std::to_string(n) + " times: the capture would hold more than " +
                              std::to_string(kMaxRecords) + " records");
      const Record last = c.records.back();
      for (uint32_t k = 1; k <= n; ++k) c.records.emplace_back(Op::Read, last.addr, last.data, last.time_ps + uint64_t{step} * k, last.result);
      continue;
    }
    if (r[0] < static_cast<uint8_t>(Op::Write) || r[0] > static_cast<uint8_t>(Op::Wait))
      bad(path, at, rec + " has unknown op " + std::to_string(r[0]));
    const Op op = static_cast<Op>(r[0]);
    if ((op == Op::Write || op == Op::Read) && r[1] > static_cast<uint8_t>(driver::BusResult::kBadValue))
      bad(path, at + 1, rec + " has unknown bus result " + std::to_string(r[1]));
    if ((op == Op::Mark || op == Op::Wait) && r[1] > 1) bad(path, at + 1, rec + " has result byte " + std::to_string(r[1]) + " (0 or 1)");
    if (op == Op::Mark) {
      const uint32_t kind = get32(r + 4);
      if (kind != static_cast<uint32_t>(driver::Mmio::Mark::kDraw) && kind != static_cast<uint32_t>(driver::Mmio::Mark::kFrame))
        bad(path, at + 4, rec + " is a mark of unknown kind " + std::to_string(kind));
    }
    if (r[2] != 0 || r[3] != 0) bad(path, at + 2, rec + " has non-zero padding bytes (must be 0)");
    c.records.emplace_back(op, get32(r + 4), get32(r + 8), get64(r + 12), r[1]);
  }
  if (c.trimmed.is_object() && c.trimmed["prologue"].get<uint64_t>() > c.records.size())
    bad(path, kFixedHeaderBytes, "the header's \"trimmed\" names a set-up of more records than the capture holds");
  return c;
}

Recorder::Recorder(driver::Mmio& inner, Capture& out, std::function<uint64_t()> now_ps)
    : inner_(inner), out_(out), now_(std::move(now_ps)) {}

driver::BusResult Recorder::write(uint32_t addr, uint32_t data) {
  const uint64_t t = now();
  const driver::BusResult s = inner_.write(addr, data);
  out_.records.emplace_back(Op::Write, addr, data, t, static_cast<uint8_t>(s));
  return s;
}

driver::BusResult Recorder::read(uint32_t addr, uint32_t& data) {
  const uint64_t t = now();
  const driver::BusResult s = inner_.read(addr, data);
  out_.records.emplace_back(Op::Read, addr, data, t, static_cast<uint8_t>(s));
  return s;
}

bool Recorder::wait_interrupt(uint64_t timeout_ps) {
  const uint64_t t = now();
  const bool woke = inner_.wait_interrupt(timeout_ps);
  out_.records.emplace_back(Op::Wait, static_cast<uint32_t>(timeout_ps), static_cast<uint32_t>(timeout_ps >> 32), t,
                            static_cast<uint8_t>(woke ? 1 : 0));
  return woke;
}

void Recorder::mark(Mark kind, uint32_t number) {
  out_.records.emplace_back(Op::Mark, static_cast<uint32_t>(kind), number, now());
  inner_.mark(kind, number);
}

ReplayMismatch::ReplayMismatch(size_t i, const Record& r, uint64_t g, bool time_mismatch)
    : std::runtime_error("replay diverged at " + describe(i, r) +
                         (time_mismatch ? ": the access happened at t=" + std::to_string(g) + " ps"
                                        : ": the chip returned " + hex(static_cast<uint32_t>(g)))),
      index(i), expected(r), got(g), timing(time_mismatch) {}

ReplayMismatch::ReplayMismatch(size_t i, const Record& r, const std::string& what)
    : std::runtime_error("replay diverged at " + describe(i, r) + ": " + what), index(i), expected(r), got(0), timing(false) {}

StopAt parse_stop(const std::string& text) {
  const size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const std::string num = colon == std::string::npos ? "" : text.substr(colon + 1);
  StopAt s;
  if (kind == "record" || kind == "access") {
    s.kind = StopAt::Kind::kRecord;
  } else if (kind == "draw") {
    s.kind = StopAt::Kind::kDraw;
  } else if (kind == "frame") {
    s.kind = StopAt::Kind::kFrame;
  } else {
    throw std::invalid_argument("stop '" + text + "': expected record:N, draw:K or frame:F");
  }
  if (num.empty() || num.size() > 18 || num.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("stop '" + text + "': '" + num + "' is not a whole number");
  s.n = std::stoull(num);
  return s;
}

std::string stop_text(const StopAt& s) {
  switch (s.kind) {
    case StopAt::Kind::kEnd: return "the end";
    case StopAt::Kind::kRecord: return "record " + std::to_string(s.n);
    case StopAt::Kind::kDraw: return "draw " + std::to_string(s.n);
    case StopAt::Kind::kFrame: return "frame " + std::to_string(s.n);
  }
  return "?";
}

size_t stop_end(const Capture& c, const StopAt& s, const std::string& path) {
  if (s.kind == StopAt::Kind::kEnd) return c.records.size();
  if (s.kind == StopAt::Kind::kRecord) {
    if (s.n > c.records.size())
      throw CaptureError(path + ": stop after record " + std::to_string(s.n) + ", the capture holds " + std::to_string(c.records.size()));
    return static_cast<size_t>(s.n);
  }
  const bool draw = s.kind == StopAt::Kind::kDraw;
  const uint32_t kind = static_cast<uint32_t>(draw ? driver::Mmio::Mark::kDraw : driver::Mmio::Mark::kFrame);
  const uint32_t command = draw ? regs::CMD_DRAW : regs::CMD_SWAP;
  uint64_t marks = 0;
  for (size_t i = 0; i < c.records.size(); ++i) {
    const Record& r = c.records[i];
    if (r.op != Op::Mark || r.addr != kind) continue;
    ++marks;
    if (r.data != s.n) continue;
    // The mark stands before the draw's (or swap's) writes: the stop takes in its command.
    for (size_t k = i + 1; k < c.records.size(); ++k)
      if (c.records[k].op == Op::Write && c.records[k].addr == command) return k + 1;
    throw CaptureError(path + ": " + stop_text(s) + " is marked at record " + std::to_string(i) + " but its " +
                       (draw ? "CMD_DRAW" : "CMD_SWAP") + " is not in the capture");
  }
  throw CaptureError(path + ": there is no " + stop_text(s) + ": the capture marks " + std::to_string(marks) + " " +
                     (draw ? "draws" : "frames") + (marks ? " (numbered from 0)" : " (it was not recorded through the driver; stop at record:N)"));
}

bool time_dependent_read(uint32_t addr) {
  if (in_memory(addr)) return false;
  const regs::RegInfo* info = regs::find_register(addr);
  return info != nullptr && info->path == regs::Path::kImmediate && addr != regs::ID;
}

namespace {

// Keeps the first few; `what` is only formatted for those (a replay off its hardware may
// differ on every one of its 10^5 STATUS polls).
void note(std::vector<std::string>& list, const std::function<std::string()>& what) {
  if (list.size() < kMaxListed) list.push_back(what());
}

}  // namespace

ReplayStats replay(const Capture& c, driver::Mmio& bus, const ReplayOptions& opt, const std::function<uint64_t()>& now_ps) {
  ReplayStats st;
  const size_t end = std::min(opt.end, c.records.size());
  for (size_t i = 0; i < end; ++i) {
    const Record& r = c.records[i];
    ++st.records;
    if (r.op == Op::Mark) {
      if (r.addr == static_cast<uint32_t>(driver::Mmio::Mark::kDraw)) ++st.draws;
      continue;  // not a bus access
    }
    if (opt.check_time && now_ps) {
      const uint64_t t = now_ps();
      if (t != r.time_ps) throw ReplayMismatch(i, r, t, true);
    }
    driver::BusResult res = driver::BusResult::kOk;
    if (r.op == Op::Write) {
      // The recorded stream may hold refused accesses (a fuzzed or faulty client): they are
      // replayed as they were, and a refused read is compared like any other.
      res = bus.write(r.addr, r.data);
      ++st.writes;
      if (r.addr == regs::CMD_SWAP) {
        ++st.swaps;
        if (opt.on_swap) opt.on_swap();
      }
    } else if (r.op == Op::Read) {
      uint32_t v = 0;
      res = bus.read(r.addr, v);
      ++st.reads;
      if (v != r.data) {
        if (opt.strict || !time_dependent_read(r.addr)) throw ReplayMismatch(i, r, v);
        ++st.reads_differed;
        note(st.differences, [&] { return describe(i, r) + ": read " + hex(v); });
      }
    } else {
      const uint64_t timeout = uint64_t{r.addr} | uint64_t{r.data} << 32;
      const bool woke = bus.wait_interrupt(timeout);
      ++st.waits;
      if (woke != (r.result != 0)) {
        if (opt.strict) throw ReplayMismatch(i, r, woke ? "the line woke the host in the replay" : "the wait timed out in the replay");
        note(st.differences, [&] { return describe(i, r) + ": " + (woke ? "woke" : "timed out") + " in the replay"; });
      }
      continue;
    }
    if (res == driver::BusResult::kBusError) ++st.bus_errors;
    if (res == driver::BusResult::kBadValue) ++st.bad_values;
    if (res != driver::BusResult::kOk) note(st.refused, [&] { return describe(i, r) + ": " + result_name(static_cast<uint8_t>(res)); });
    if (static_cast<uint8_t>(res) != r.result) {
      const std::string what = std::string("the bus answered ") + result_name(static_cast<uint8_t>(res)) + ", recorded " +
                               result_name(r.result);
      if (opt.strict) throw ReplayMismatch(i, r, what);
      note(st.differences, [&] { return describe(i, r) + ": " + what; });
    }
  }
  return st;
}

ReplayStats replay(const Capture& c, driver::Mmio& bus, const std::function<void()>& on_swap,
                   const std::function<uint64_t()>& now_ps) {
  ReplayOptions o;
  o.check_time = static_cast<bool>(now_ps);
  o.on_swap = on_swap;
  return replay(c, bus, o, now_ps);
}

Capture trim(const Capture& c, size_t end) {
  Capture t = c;
  t.records.resize(std::min(end, c.records.size()));
  return t;
}

std::string describe_access(const Record& r) {
  std::ostringstream o;
  o << (r.op == Op::Write ? "W " : "R ");
  const regs::RegInfo* info = in_memory(r.addr) ? nullptr : regs::find_register(r.addr);
  if (in_memory(r.addr)) {
    o << "MEM[" << hex(r.addr - regs::MEMORY_BASE) << "]";
  } else if (info) {
    o << info->name;
  } else {
    o << "UNMAPPED[" << hex(r.addr) << "]";
  }
  o << (r.op == Op::Write ? " = " : " -> ") << hex(r.data);
  if (info && info->is_float) {
    float f;
    std::memcpy(&f, &r.data, 4);
    o << " (" << f << ")";
  } else if (info && info->field_count > 0) {
    o << " (";
    for (uint32_t k = 0; k < info->field_count; ++k) {
      const regs::FieldInfo& fi = info->fields[k];
      const uint32_t mask = fi.width >= 32 ? 0xFFFFFFFFu : ((1u << fi.width) - 1u);
      const uint32_t v = (r.data >> fi.shift) & mask;
      o << (k ? " " : "") << fi.name << "=";
      if (const char* name = regs::enum_name(fi, v)) {
        o << name;
      } else {
        o << v;
      }
    }
    o << ")";
  }
  if (r.result != 0) o << " [" << result_name(r.result) << "]";
  return o.str();
}

std::string describe_state(const std::function<uint32_t(uint32_t addr)>& reg) {
  std::string out;
  for (uint32_t i = 0; i < regs::kRegTableSize; ++i) {
    const regs::RegInfo& info = regs::kRegTable[i];
    if (info.path != regs::Path::kFifo || std::strncmp(info.name, "CMD_", 4) == 0) continue;
    // "W NAME = value (fields)" without the direction: a register's content, not an access.
    out += "  " + describe_access(Record(Op::Write, info.addr, reg(info.addr), 0)).substr(2) + "\n";
  }
  return out;
}

std::string describe(size_t index, const Record& r) {
  std::ostringstream o;
  char t[32];
  std::snprintf(t, sizeof t, "t=%.6fus", static_cast<double>(r.time_ps) * 1e-6);
  o << "#" << index << " " << t << " ";
  switch (r.op) {
    case Op::Mark:
      o << "-- " << (r.addr == static_cast<uint32_t>(driver::Mmio::Mark::kDraw) ? "draw " : "frame ") << r.data
        << (r.addr == static_cast<uint32_t>(driver::Mmio::Mark::kDraw) ? "" : " ends (swap)");
      break;
    case Op::Wait: {
      char w[48];
      std::snprintf(w, sizeof w, "%.3fus", static_cast<double>(uint64_t{r.addr} | uint64_t{r.data} << 32) * 1e-6);
      o << "wait for the interrupt line (<= " << w << "): " << (r.result ? "woke" : "timed out");
      break;
    }
    default: o << describe_access(r); break;
  }
  return o.str();
}

}  // namespace rg1::capture
