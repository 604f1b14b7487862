// The SDRAM controller's pins, cycle by cycle, and the interface both of its models implement:
// the RTL (rtl::MemCtlRtl, rtl_model/rtl/rg1_memctl.sv verilated) and the C++ reference
// (mem::SdramController). A test or a timing model drives either through MemCtlModel::step and
// can run both in lockstep (mem::Lockstep). docs/rtl.md, "Memory controller", has the timing.
#pragma once

#include <cstdint>

namespace rg1::mem {

// Ports the pin structs carry; the RTL's NumClients is at most this.
constexpr uint32_t kMaxClients = 8;

// The client ports of the chip: scanout first (port 0 has fixed priority), then the approx
// model's clients in rg1::sc::Client order (rg1_memctl_pkg::client_e).
enum Port : uint8_t {
  kPortScanout, kPortZRead, kPortZWrite, kPortColorWrite, kPortColorRead, kPortVertex, kPortHost,
  kPortCount
};

// The controller's parameters. Defaults: rg1::sc::MemoryParams (bus_bytes, row_bytes, banks,
// row_miss_cycles) and the RTL package's MaxBurstDefault / RspDepthDefault.
struct MemCtlConfig {
  uint32_t clients = kPortCount;
  uint32_t bus_bytes = 8;         // power of two, 1..8 (the pins carry 64-bit words)
  uint32_t row_bytes = 2048;      // power of two, > bus_bytes
  uint32_t banks = 4;             // power of two, >= 2; row r is in bank r mod banks
  uint32_t row_miss_cycles = 6;   // dead bus cycles when a request changes its bank's open row
  uint32_t max_burst = 16;        // longest burst, bus words; power of two, 2..row words
  uint32_t rsp_depth = 32;        // read response buffer per client, words; power of two >= max_burst

  uint32_t row_words() const { return row_bytes / bus_bytes; }
  bool operator==(const MemCtlConfig& o) const {
    return clients == o.clients && bus_bytes == o.bus_bytes && row_bytes == o.row_bytes &&
           banks == o.banks && row_miss_cycles == o.row_miss_cycles && max_burst == o.max_burst &&
           rsp_depth == o.rsp_depth;
  }
  bool operator!=(const MemCtlConfig& o) const { return !(*this == o); }
};

// Throws std::invalid_argument naming the first parameter out of range.
void validate(const MemCtlConfig& c);

// One client's inputs in one cycle.
struct ClientIn {
  bool req_valid = false;
  bool req_write = false;
  uint32_t req_addr = 0;  // bus-word address (byte address / bus_bytes)
  uint32_t req_len = 0;   // words - 1
  uint64_t wr_data = 0;   // the next beat of the client's granted writes
  uint8_t wr_strb = 0;
  bool rsp_ready = false;
};

struct MemCtlIn {
  ClientIn c[kMaxClients];
  uint64_t mem_rdata = 0;  // the word the array read in the previous cycle
  bool cnt_clear = false;
  // Bit c: client c's fields may differ from the previous step's. A model may keep the inputs of
  // the other clients as they were, so a caller that clears a bit must leave that client alone
  // until it sets it again (BurstPlayer does; every other caller keeps the default, all set).
  uint32_t changed = ~0u;
};

struct ClientOut {
  bool req_ready = false;
  bool wr_beat = false;
  bool wr_done = false;
  bool rsp_valid = false;
  bool rsp_last = false;   // meaningful under rsp_valid
  uint64_t rsp_data = 0;   // meaningful under rsp_valid
};

struct MemCtlOut {
  ClientOut c[kMaxClients];
  bool mem_en = false, mem_we = false;
  uint32_t mem_addr = 0;   // meaningful under mem_en
  uint64_t mem_wdata = 0;  // 0 unless mem_we
  uint8_t mem_wstrb = 0;   // 0 unless mem_we
  uint32_t cnt_busy = 0, cnt_row_miss = 0;
  bool idle = true;
};

// Throws std::invalid_argument when a valid request's burst would leave its row (the RTL
// asserts the same; clients split their traffic at row boundaries, mem::split_bursts).
// Inline: the pin models call it for every port in every cycle.
[[noreturn]] void request_crosses_row();  // throws what check_request names
inline void check_request(const ClientIn& x, const MemCtlConfig& c) {
  if (!x.req_valid) return;
  const uint32_t words = (x.req_len & (c.max_burst - 1)) + 1;
  if ((x.req_addr & (c.row_words() - 1)) + words > c.row_words()) request_crosses_row();
}

// The meaningful outputs are equal (the qualified fields only under their valid). Fills `why`
// with the first difference.
bool same_outputs(const MemCtlOut& a, const MemCtlOut& b, uint32_t clients, const char** why);

class MemCtlModel {
 public:
  virtual ~MemCtlModel() = default;
  virtual const MemCtlConfig& config() const = 0;
  // One clock: `out` receives the outputs settled on `in` before the rising edge, then the edge
  // commits. Inputs of a cycle must not depend on that cycle's outputs (the RTL has
  // combinational paths from req_valid_i to req_ready_o and from wr_data_i to mem_wdata_o).
  virtual void step(const MemCtlIn& in, MemCtlOut& out) = 0;
  virtual uint64_t cycles() const = 0;  // steps since reset
};

}  // namespace rg1::mem
