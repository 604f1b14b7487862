// The unit of work that flows between the timing model's pipeline units: a few triangles of one
// draw (or one clear, one resolve), already costed per unit and per memory client, so a unit's
// thread only charges its own share and passes the batch on.
#pragma once

#include <cstdint>
#include <vector>

#include "rtl_model/mem/traffic.h"

namespace rg1::sc {

// Units with a thread of their own, in pipeline order.
enum Unit : uint8_t { kCp, kTnl, kSetup, kRaster, kZunit, kColor, kUnitCount };
// Pipeline units after the command processor, and so the FIFOs that feed them.
constexpr int kFirstStage = kTnl;
constexpr int kStageCount = kUnitCount - kFirstStage;

enum Client : uint8_t { kZRead, kZWrite, kColorWrite, kColorRead, kVertex, kScanout, kHost, kClientCount };

inline const char* unit_name(int u) {
  static const char* const n[kUnitCount] = {"cp", "tnl", "setup", "raster", "zunit", "color"};
  return n[u];
}
inline const char* client_name(int c) {
  static const char* const n[kClientCount] = {"z_read", "z_write", "color_write", "color_read",
                                              "vertex", "scanout", "host"};
  return n[c];
}

struct MemTraffic {
  uint64_t bytes = 0;
  uint64_t row_misses = 0;
  uint64_t words = 0;  // bus words occupied, when counted per burst (MemoryParams::span_words)
  MemTraffic& operator+=(const MemTraffic& o) {
    bytes += o.bytes;
    row_misses += o.row_misses;
    words += o.words;
    return *this;
  }
};

// One contiguous access of a client, in the order the unit issues it: what a request-order page
// model (MemoryParams::request_order) replays when the request reaches the controller.
struct MemRange {
  uint32_t addr = 0, bytes = 0;
  Client client = kZRead;
};

// What a request-order page model (DramPages) needs of a memory unit's accesses of one batch to
// replay them exactly from whatever rows are open then. A bank's misses depend on the rows open
// before only through the bank's first access: after that, each access that enters another row
// than the bank's last is a miss in any state. So per unit and bank touched the batch keeps the
// first row, who opened it and the last row (a BankRows), and per client the misses after the
// first accesses (WorkBatch::row_changes). RowTracer builds them, DramPages::replay() plays them.
struct BankRows {
  uint32_t first = 0, last = 0;
  uint8_t unit = 0;  // row_trace_of() of the client
  uint8_t bank = 0;
  Client client = kZRead;  // the first access's
};

// The memory clients of each pipeline unit, numbered: the accesses the unit's share of a batch
// replays together, in issue order; -1 for a client no pipeline unit issues.
inline int row_trace_of(Client c) {
  static const int8_t t[kClientCount] = {1, 1, 2, 2, 0, -1, -1};
  return t[c];
}
constexpr int kRowTraces = 3;

struct WorkBatch {
  uint32_t draw = 0;       // 1-based draw number, 0 for clears and resolves
  uint32_t region = 0;     // the command's entry in the region ledger (region_stats.h)
  bool last = false;       // the last batch of its command
  uint32_t triangles = 0;  // input triangles
  uint64_t cycles[kUnitCount] = {};
  MemTraffic mem[kClientCount];
  // With a pin-level memory model (MemoryController::use_model): the batch's bursts at the
  // addresses the units touch, in the order they issue them, port = port_of(client). Empty
  // otherwise, so the arithmetic path copies nothing.
  std::vector<mem::Burst> bursts;
  // With MemoryParams::request_order: the batch's accesses for the controller's page model, per
  // unit (row_trace_of()), as BankRows and row changes; with more banks than a trace follows
  // (RowTracer::kBanks), each access in `ranges` instead. Empty otherwise.
  std::vector<BankRows> bank_rows;
  uint32_t row_changes[kClientCount] = {};
  std::vector<MemRange> ranges;
};

// The memory controller's port of each client (rg1::mem::Port): scanout is port 0.
inline uint8_t port_of(Client c) {
  static const uint8_t p[kClientCount] = {mem::kPortZRead,    mem::kPortZWrite, mem::kPortColorWrite,
                                          mem::kPortColorRead, mem::kPortVertex, mem::kPortScanout,
                                          mem::kPortHost};
  return p[c];
}

}  // namespace rg1::sc
