// Speed of the SDRAM controller models stepped alone: the verilated RTL (rtl::MemCtlRtl) and the
// C++ reference (mem::SdramController), on a saturating stream from three ports (16-word Z
// reads, Z writes and colour writes over eight rows), inputs rebuilt every cycle as a client
// would, no traffic driver.
//   rg1_memctl_bench [cycles]   (default 4,000,000)
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "rtl_model/mem/sdram_controller.h"
#include "rtl_model/rtl/memctl_rtl.h"

namespace {

struct Speed {
  double wall, cpu;
  uint64_t grants, busy;
};

Speed run(rg1::mem::MemCtlModel& m, uint64_t cycles) {
  rg1::mem::MemCtlIn in;
  rg1::mem::MemCtlOut out;
  uint32_t next[3] = {0, 0, 0};
  const uint8_t ports[3] = {rg1::mem::kPortZRead, rg1::mem::kPortZWrite, rg1::mem::kPortColorWrite};
  uint64_t grants = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  for (uint64_t t = 0; t < cycles; ++t) {
    for (int k = 0; k < 3; ++k) {
      rg1::mem::ClientIn& x = in.c[ports[k]];
      x.req_valid = true;
      x.req_write = k != 0;
      // Row (k*3 + next/16) % 8 of the 2048-byte rows, 16 words at a time.
      x.req_addr = ((k * 3 + next[k] / 16) % 8) * 256 + (next[k] % 16) * 16;
      x.req_len = 15;
      x.wr_data = t;
      x.wr_strb = 0xFF;
      x.rsp_ready = true;
    }
    in.mem_rdata = t;
    m.step(in, out);
    for (int k = 0; k < 3; ++k)
      if (out.c[ports[k]].req_ready) {
        ++next[k];
        ++grants;
      }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return {wall, cpu, grants, out.cnt_busy};
}

}  // namespace

int main(int argc, char** argv) {
  const uint64_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 4000000u;
  rg1::rtl::MemCtlRtl rtl;
  rg1::mem::SdramController ref;
  for (rg1::mem::MemCtlModel* m : {static_cast<rg1::mem::MemCtlModel*>(&rtl), static_cast<rg1::mem::MemCtlModel*>(&ref)}) {
    const Speed s = run(*m, n);
    std::printf("%s: %llu cycles, %llu bursts, busy %llu: %.2f M cycles/s wall, %.2f M cycles per CPU second\n",
                m == &rtl ? "RTL (verilated)" : "C++ reference  ", static_cast<unsigned long long>(n),
                static_cast<unsigned long long>(s.grants), static_cast<unsigned long long>(s.busy),
                static_cast<double>(n) / s.wall / 1e6, static_cast<double>(n) / s.cpu / 1e6);
  }
  return 0;
}
