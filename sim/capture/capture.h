// Register-stream capture and replay. A capture is every host access of a run, in order, with
// its simulated time, how the bus answered and, for reads, the value the chip returned; the
// driver's debug marks (where each draw and frame begins) and the host's sleeps on the
// interrupt line are kept beside them. Replaying it on the chip it was made on reproduces the
// image and the cycle count, and stops at the first read that returns something else.
//
// File format (.rg1cap, little-endian), documented in docs/capture.md:
//   header  "RG1CAP\r\n", u32 version (3; 2 still read), u32 memory_bytes, u32 flags (0), u32 n,
//           n bytes of JSON: {"rg1_version", "fidelity", "config": {tunable: value},
//           "trimmed" (only in a capture trimmed mid-stream, sim/capture/trim_range.h)}
//   record  u8 op, u8 result, u8 pad[2], u32 addr, u32 data, u64 time_ps           (20 bytes)
//           op 5 (version 3, file only): the read before repeated `addr` (>= 2) more times,
//           each `data` ps after the one before; result, pad and time 0
//   trailer "END!", u64 record count, u32 FNV-1a hash of the header and all records
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/mmio.h"

namespace rg1::capture {

// Write, Read: a bus access (`result` is how it ended, a driver::BusResult). Mark: a driver
// mark, `addr` its kind (driver::Mmio::Mark), `data` its number. Wait: the host slept on the
// interrupt line for at most addr | data << 32 ps; `result` is 1 when the line woke it.
enum class Op : uint8_t { Write = 1, Read = 2, Mark = 3, Wait = 4 };

struct Record {
  Op op = Op::Write;
  uint32_t addr = 0;
  uint32_t data = 0;     // written value, or the value the read returned
  uint64_t time_ps = 0;  // simulated time of the access (0 in the functional fidelity)
  uint8_t result = 0;    // see Op
  Record() = default;
  Record(Op o, uint32_t a, uint32_t d, uint64_t t, uint8_t res = 0) : op(o), addr(a), data(d), time_ps(t), result(res) {}
  bool access() const { return op == Op::Write || op == Op::Read; }
};

struct Capture {
  uint32_t memory_bytes = 4u << 20;
  // What it was made on, from the header: the rg1 that wrote it, the fidelity and every
  // tunable's value (render::config_json), so a replay on other hardware can say what differs.
  std::string rg1_version;
  std::string fidelity = "functional";
  nlohmann::json config = nlohmann::json::object();
  // A capture trimmed from the middle of another (trim_range.h): {"from", "to", "of",
  // "prologue"}, its first `prologue` records setting up the state; null otherwise.
  nlohmann::json trimmed;
  std::vector<Record> records;
};

// Every message names the file and, for a malformed file, the byte offset of what is wrong.
struct CaptureError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Version 3 adds the repeat record (a run of identical, evenly spaced reads in one record);
// version 2 files still read.
constexpr uint32_t kFormatVersion = 3;
constexpr uint32_t kMaxHeaderJsonBytes = 64u << 10;

// The rg1 version this build writes into headers.
const char* tool_version();

void write_capture(const std::string& path, const Capture& c);  // throws CaptureError
Capture read_capture(const std::string& path);                  // throws CaptureError
// The same from the file's bytes; `path` names it in messages.
Capture parse_capture(const std::string& bytes, const std::string& path);  // throws CaptureError
std::string serialize_capture(const Capture& c);

// A bus that records every access it forwards, the driver's marks and the host's waits.
// `now_ps` gives the simulated time.
class Recorder final : public driver::Mmio {
 public:
  Recorder(driver::Mmio& inner, Capture& out, std::function<uint64_t()> now_ps = {});
  driver::BusResult write(uint32_t addr, uint32_t data) override;
  driver::BusResult read(uint32_t addr, uint32_t& data) override;
  uint64_t now_ps() override { return inner_.now_ps(); }
  bool wait_interrupt(uint64_t timeout_ps) override;
  void mark(Mark kind, uint32_t number) override;

 private:
  uint64_t now() { return now_ ? now_() : 0; }
  driver::Mmio& inner_;
  Capture& out_;
  std::function<uint64_t()> now_;
};

// The first read whose value differs from the capture, or (when the replay knows the time)
// the first access that happens at another time than it did in the capture, or the first
// access the bus answered otherwise.
struct ReplayMismatch : std::runtime_error {
  size_t index;
  Record expected;
  uint64_t got;  // the value read, or the time in ps
  bool timing;
  ReplayMismatch(size_t i, const Record& r, uint64_t g, bool time_mismatch = false);
  // Any other difference (the bus answered otherwise, the interrupt line woke otherwise).
  ReplayMismatch(size_t i, const Record& r, const std::string& what);
};

// A point in a capture: after N records, after draw K's CMD_DRAW, after frame F's CMD_SWAP.
struct StopAt {
  enum class Kind { kEnd, kRecord, kDraw, kFrame } kind = Kind::kEnd;
  uint64_t n = 0;
};
// "record:N" (also "access:N"), "draw:K" or "frame:F"; throws std::invalid_argument.
StopAt parse_stop(const std::string& text);
std::string stop_text(const StopAt& s);
// How many records the stop takes in, from the start: the replay issues records [0, end).
// Draws and frames are found by the driver's marks; throws CaptureError when the capture has
// no such draw or frame (naming how many it has).
size_t stop_end(const Capture& c, const StopAt& s, const std::string& path);

// Registers whose value depends on time or on the chip's configuration (STATUS, INT_STATUS,
// FENCE_DONE, VSYNC_COUNT, the counters): an untimed replay or one on other hardware reports
// their differences instead of stopping.
bool time_dependent_read(uint32_t addr);

struct ReplayOptions {
  size_t end = std::numeric_limits<size_t>::max();  // replay records [0, end)
  // Every access must happen at its recorded simulated time (needs now_ps).
  bool check_time = false;
  // false (--untimed, other hardware): a differing read of a time_dependent_read register, a
  // differing bus result or wake-up is counted and the replay goes on; memory and ID reads
  // still stop it.
  bool strict = true;
  std::function<void()> on_swap;  // after each CMD_SWAP write
};

struct ReplayStats {
  size_t writes = 0, reads = 0, swaps = 0, draws = 0, waits = 0, records = 0;
  size_t reads_differed = 0;              // not strict: reads that gave another value than recorded
  std::vector<std::string> differences;   // the first few of them, described
  size_t bus_errors = 0, bad_values = 0;  // accesses the chip refused in this replay
  std::vector<std::string> refused;       // the first few of those, described
};

// Issues records [0, opt.end) on `bus`; throws ReplayMismatch at the first strict difference.
ReplayStats replay(const Capture& c, driver::Mmio& bus, const ReplayOptions& opt,
                   const std::function<uint64_t()>& now_ps = {});
// The whole capture, strict; with `now_ps` every access must also happen at its time.
ReplayStats replay(const Capture& c, driver::Mmio& bus, const std::function<void()>& on_swap = {},
                   const std::function<uint64_t()>& now_ps = {});

// The first `end` records of `c` as a capture of their own (a trimmed capture). Its header is
// the original's; the replay of the trimmed file reproduces the original up to that point.
Capture trim(const Capture& c, size_t end);

// One line: "#12 t=1.234567us W RENDER_CTRL = 0x00000079 (CULL=BACK FLAT=0 ...)"; marks read
// "#40 t=... -- draw 3", waits "#41 t=... wait for the interrupt line (<= 1000us): woke".
std::string describe(size_t index, const Record& r);
// The register write or read of a record with its fields (enum values by name), no index or time.
std::string describe_access(const Record& r);

// The chip's state registers (every FIFO-path register but the commands), one a line with its
// fields decoded, read through `reg` (a debug port: they are write-only on the bus).
std::string describe_state(const std::function<uint32_t(uint32_t addr)>& reg);
}  // namespace rg1::capture
