// Cycle-exact C++ reference of the SDRAM controller RTL (rtl_model/rtl/rg1_memctl.sv): the same
// state, the same arbitration and the same outputs every cycle, written from the timing rules in
// docs/rtl.md ("Memory controller"), not from the SystemVerilog. Plain C++, no SystemC, no
// Verilator, so a timing model can use it as a fast memory twin.
#pragma once

#include <cstdint>
#include <vector>

#include "rtl_model/mem/memctl_if.h"

namespace rg1::mem {

class SdramController final : public MemCtlModel {
 public:
  explicit SdramController(const MemCtlConfig& c = {});  // throws std::invalid_argument

  const MemCtlConfig& config() const override { return cfg_; }
  // Throws std::invalid_argument on a burst that leaves its row (the RTL asserts the same).
  void step(const MemCtlIn& in, MemCtlOut& out) override;
  uint64_t cycles() const override { return cycle_; }

 private:
  enum class State : uint8_t { kIdle, kOpen, kData };

  struct RspBuffer {
    std::vector<uint64_t> data;
    std::vector<uint8_t> last;
    uint32_t wptr = 0, rptr = 0, count = 0;
    uint32_t reserved = 0;  // buffered words plus words still to come from granted reads
  };

  // The port granted in this cycle's slot, or -1: port 0 if it asks, else round robin.
  int arbitrate(const MemCtlIn& in) const;

  MemCtlConfig cfg_;
  uint32_t col_bits_ = 0, bank_bits_ = 0, addr_mask_ = 0, len_mask_ = 0;

  State state_ = State::kIdle;
  uint32_t miss_left_ = 0, beats_left_ = 0;
  uint32_t cur_client_ = 0, cur_addr_ = 0;
  bool cur_write_ = false;
  std::vector<uint8_t> open_valid_;
  std::vector<uint32_t> open_tag_;
  uint32_t rr_ = 1;
  std::vector<RspBuffer> rsp_;
  bool rd_valid_ = false, rd_last_ = false;
  uint32_t rd_client_ = 0;
  uint32_t cnt_busy_ = 0, cnt_row_miss_ = 0;
  uint64_t cycle_ = 0;
};

}  // namespace rg1::mem
