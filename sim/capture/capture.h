// Register-stream capture and replay. A capture is every host access of a run, in order, with
// its simulated time and, for reads, the value the chip returned; replaying it on a chip
// without the driver must reproduce the image and the cycle count, and stops at the first read
// that returns something else.
//
// File format (.rg1cap, little-endian), documented in docs/capture.md:
//   header  "RG1CAP\r\n", u32 version (1), u32 memory_bytes, u32 flags (0), u32 reserved (0)
//   record  u8 op (1 write, 2 read), u8 pad[3], u32 addr, u32 data, u64 time_ps   (20 bytes)
//   trailer "END!", u64 record count, u32 FNV-1a hash of the header and all records
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "driver/mmio.h"

namespace rg1::capture {

enum class Op : uint8_t { Write = 1, Read = 2 };

struct Record {
  Op op = Op::Write;
  uint32_t addr = 0;
  uint32_t data = 0;     // written value, or the value the read returned
  uint64_t time_ps = 0;  // simulated time of the access (0 in the functional fidelity)
};

struct Capture {
  uint32_t memory_bytes = 4u << 20;
  std::vector<Record> records;
};

struct CaptureError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void write_capture(const std::string& path, const Capture& c);  // throws CaptureError
Capture read_capture(const std::string& path);                  // throws CaptureError
// The same from the file's bytes; `path` names it in messages.
Capture parse_capture(const std::string& bytes, const std::string& path);  // throws CaptureError

// A bus that records every access it forwards. `now_ps` gives the simulated time.
class Recorder final : public driver::Mmio {
 public:
  Recorder(driver::Mmio& inner, Capture& out, std::function<uint64_t()> now_ps = {});
  driver::BusResult write(uint32_t addr, uint32_t data) override;
  driver::BusResult read(uint32_t addr, uint32_t& data) override;
  uint64_t now_ps() override { return inner_.now_ps(); }
  bool wait_interrupt(uint64_t timeout_ps) override { return inner_.wait_interrupt(timeout_ps); }

 private:
  driver::Mmio& inner_;
  Capture& out_;
  std::function<uint64_t()> now_;
};

// The first read whose value differs from the capture, or (when the replay knows the time)
// the first access that happens at another time than it did in the capture.
struct ReplayMismatch : std::runtime_error {
  size_t index;
  Record expected;
  uint64_t got;  // the value read, or the time in ps
  bool timing;
  ReplayMismatch(size_t i, const Record& r, uint64_t g, bool time_mismatch = false);
};

struct ReplayStats {
  size_t writes = 0, reads = 0, swaps = 0;
};

// Issues every access of the capture on `bus`; throws ReplayMismatch at the first read that
// differs. `on_swap` is called after each CMD_SWAP write. With `now_ps`, every access must also
// happen at the simulated time the capture recorded.
ReplayStats replay(const Capture& c, driver::Mmio& bus, const std::function<void()>& on_swap = {},
                   const std::function<uint64_t()>& now_ps = {});

// One line: "#12 t=1.234567us W MODELVIEW[3] = 0x3F800000 (1)".
std::string describe(size_t index, const Record& r);

}  // namespace rg1::capture
