// One way to open a device on any fidelity: a Board owns a chip and runs a host program
// against its bus. The program gets the driver's Mmio and nothing else, so the same program
// (the driver and its client, or a capture replay) runs on every fidelity unchanged:
//
//   rg1::platform::FunctionalBoard board;            // or ApproxBoard board(cfg);
//   board.run([](rg1::driver::Mmio& bus) {
//     rg1::driver::Device dev(bus, board.memory_bytes());
//     ...
//   });
//
// What the program throws comes out of run(). docs/driver.md walks through an example.
#pragma once

#include <cstdint>
#include <functional>

#include "driver/mmio.h"

namespace rg1::platform {

using Program = std::function<void(driver::Mmio& bus)>;

class Board {
 public:
  virtual ~Board() = default;
  // Runs `program` once against the chip's bus and returns when it has returned. On the approx
  // chip it runs in the host CPU's thread and simulated time ends with it.
  virtual void run(const Program& program) = 0;
  virtual uint32_t memory_bytes() const = 0;
  virtual const char* fidelity() const = 0;
};

}  // namespace rg1::platform
