// Traffic for the SDRAM controller models: bursts from byte ranges, a word array standing for the
// SDRAM's cells, a driver that plays a list of bursts through any MemCtlModel (a client per port
// that offers its bursts in order, supplies write data, takes responses with optional stalls and
// checks every word read against what was written), and a lockstep pair that runs two models on
// the same inputs and stops at the first output that differs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rtl_model/mem/memctl_if.h"

namespace rg1::mem {

struct Burst {
  uint8_t port = 0;
  bool write = false;
  uint32_t addr = 0;   // bus-word address
  uint32_t words = 1;  // 1 .. max_burst, inside one row
  // Byte strobes of the first and last word (partial words of a byte range); the words between
  // write all bytes. random_strb draws every word's strobe from the driver's seed instead.
  uint8_t first_strb = 0xFF, last_strb = 0xFF;
  bool random_strb = false;
  uint64_t not_before = 0;  // first cycle the port may offer it
  int64_t after = -1;       // a burst (index) that must have been granted in an earlier cycle
};

struct BurstResult {
  uint64_t grant = 0;  // cycle of the request handshake
  uint64_t done = 0;   // cycle of the last write beat, or of the last response handshake
};

// Appends the bursts a client issues for bytes [byte_addr, byte_addr + bytes): whole bus words,
// cut at row boundaries and at max_burst words, with the strobes of the partial end words.
void split_bursts(uint8_t port, bool write, uint32_t byte_addr, uint32_t bytes, const MemCtlConfig& c,
                  std::vector<Burst>& out);

// The SDRAM's cells: a synchronous array of 64-bit words. Outside it, reads give 0 and writes are
// dropped (as video memory refuses an access outside itself).
class WordArray {
 public:
  explicit WordArray(uint32_t words) : w_(words, 0) {}
  uint32_t size() const { return static_cast<uint32_t>(w_.size()); }
  uint64_t read(uint32_t a) const { return a < w_.size() ? w_[a] : 0; }
  void write(uint32_t a, uint64_t data, uint8_t strb);
  bool operator==(const WordArray& o) const { return w_ == o.w_; }

 private:
  std::vector<uint64_t> w_;
};

struct DriveOptions {
  uint32_t rsp_stall = 0;  // chance per cycle and port, in 1/256, that a client is not ready
  uint64_t seed = 1;       // write data, random strobes and stalls
  uint64_t watchdog = 100000;  // cycles without progress before drive() gives up
};

struct DriveStats {
  uint64_t cycles = 0;           // until every burst is done and the controller idle
  uint64_t busy = 0, row_misses = 0;  // the controller's counters at the end
  uint64_t words_read = 0, words_written = 0;
};

// Plays `bursts` through `m` from its current state until all are done and it is idle;
// results[i] belongs to bursts[i] (cycles counted from the call). Throws std::runtime_error when a
// word read differs from the last one written there (in grant order), a response or a write beat
// comes unasked, or nothing moves for opts.watchdog cycles.
DriveStats drive(MemCtlModel& m, const std::vector<Burst>& bursts, WordArray& array,
                 const DriveOptions& opts = {}, std::vector<BurstResult>* results = nullptr);

// What a timing model needs of a pin-level controller, played fast: a client's bursts in issue
// order, each offered from the cycle after the one before it was granted (drive() with every
// `after` the previous burst and no `not_before`), responses always taken. It keeps its state
// between calls, so a call allocates nothing once its buffers have grown, and it moves no data:
// write beats carry zeros under the burst's real strobes and read words are not checked, since
// the controller's timing does not depend on data. Grant and done cycles, the cycle count and the
// counters are drive()'s for the same bursts (Rtl.MemCtlPlayerTimesLikeDrive).
class BurstPlayer {
 public:
  // Plays `bursts` (their `after` and `not_before` are ignored: the order is the dependency)
  // through `m` from its current state until all are done and it is idle. results[i] belongs to
  // bursts[i], cycles counted from the call. Throws std::invalid_argument on a bad port or length,
  // std::runtime_error on a write beat, done or response no burst asked for, or when nothing moves
  // for `watchdog` cycles.
  DriveStats play(MemCtlModel& m, const std::vector<Burst>& bursts, std::vector<BurstResult>& results,
                  uint64_t watchdog = 100000);

 private:
  struct Open {             // a granted burst not yet done
    uint32_t burst, left;   // its index; beats (writes) or words (reads) still to come
  };
  struct PortQueue {        // a port's granted bursts, oldest first, in one reused vector
    std::vector<Open> v;
    size_t head = 0;
    bool empty() const { return head == v.size(); }
    Open& front() { return v[head]; }
    void pop() {
      if (++head == v.size()) { v.clear(); head = 0; }
    }
  };
  MemCtlIn in_;
  MemCtlOut out_;
  PortQueue writes_[kMaxClients], reads_[kMaxClients];
};

// Two models, one input stream: step() runs both and throws std::runtime_error naming the cycle
// and the first output that differs. Outputs are a's.
class Lockstep final : public MemCtlModel {
 public:
  Lockstep(MemCtlModel& a, MemCtlModel& b);
  const MemCtlConfig& config() const override { return a_.config(); }
  void step(const MemCtlIn& in, MemCtlOut& out) override;
  uint64_t cycles() const override { return a_.cycles(); }
  uint64_t compared() const { return compared_; }

 private:
  MemCtlModel &a_, &b_;
  uint64_t compared_ = 0;
};

}  // namespace rg1::mem
