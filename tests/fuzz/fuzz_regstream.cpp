// libFuzzer: any stream of bus accesses into the host interface and the command processor of
// the functional chip. Each access is 1 selector byte and the bytes it needs; addresses lean
// towards the register map, commands and the memory aperture so that the fuzzer reaches draws,
// clears, resolves and swaps. Every refusal must be a bus error or a counter, never a crash.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "rg1/regs.h"
#include "rtl_model/chip/functional_chip.h"
#include "rtl_model/regs/reg_info.h"

using namespace rg1::regs;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rg1::fuzz::Input in(data, size);
  // Mostly tiny boards (4..64 KiB), where a 64 x 64 target fits and larger ones, meshes and
  // FB_BASE values past the end exercise the bus-error and out-of-range paths. A board costs its
  // size per input even though calloc leaves it untouched: ASan poisons and unpoisons its shadow
  // when it is mapped, handed out and freed. With one input in 16 on 1..4 MiB, that was most of
  // the harness's time. Now an input whose first byte is a multiple of 16 gets 256 KiB..1 MiB
  // (a 64 x 64 target with 4 samples and two buffers fits), and one whose first byte is 0 (one
  // in 256) the default board's 1..4 MiB.
  const uint8_t board = in.u8();
  const uint32_t memory = board % 16 != 0 ? (1u + in.pick(16)) << 12
                          : board == 0    ? (1u + in.pick(4)) << 20
                                          : (1u + in.pick(4)) << 18;
  rg1::chip::FunctionalChip chip({memory});
  // The reset render target is 640 x 480; a small one keeps each clear and draw to microseconds,
  // so the fuzzer spends its time on decode paths rather than on filling pixels.
  chip.write32(FB_SIZE, fb_size::WIDTH.put(32) | fb_size::HEIGHT.put(24));
  for (int n = 0; n < 4096 && !in.empty(); ++n) {
    const uint8_t sel = in.u8();
    uint32_t addr = 0;
    switch (sel & 7) {
      case 0: case 1: case 2:
        addr = kRegTable[in.u16() % kRegTableSize].addr;
        break;
      case 3:
        addr = (sel & 8) ? CMD_DRAW : ((sel & 16) ? CMD_CLEAR : CMD_SWAP);
        break;
      case 4:
        addr = MEMORY_BASE + (in.u32() % MEMORY_SIZE);
        break;
      case 5:
        addr = FB_SIZE;
        break;
      default:
        addr = in.u32();
        break;
    }
    uint32_t value = in.u32();
    if (addr == CMD_DRAW) value %= 1024;  // index counts beyond this only cost time
    // Render targets up to 64 x 64, and one in eight as written (up to the field's 4095).
    if (addr == FB_SIZE && (sel & 0x38) != 0x38)
      value = fb_size::WIDTH.put(1 + fb_size::WIDTH.get(value) % 64) | fb_size::HEIGHT.put(1 + fb_size::HEIGHT.get(value) % 64);
    if ((sel & 0xC0) == 0xC0) {
      uint32_t got = 0;
      chip.read32(addr, got);
    } else {
      chip.write32(addr, value);
    }
  }
  // The scanout is w x h x 4 bytes whatever the board holds, allocated and zeroed: 16 MiB for a
  // 2048 x 2048 target, most of an input's time when it was read back every time. The read
  // stops at the first row past the board's end and leaves the rest zero, so it is checked
  // where the scanout is at most twice the board (which runs past the end) or 256 KiB; a larger
  // one only adds zeros to allocate.
  const uint32_t target = chip.processor().reg(FB_SIZE);
  const uint64_t scanout = uint64_t{fb_size::WIDTH.get(target)} * fb_size::HEIGHT.get(target) * 4;
  if (scanout <= std::max<uint64_t>(2ull * memory, 256u << 10)) {
    int w = 0, h = 0;
    if (chip.capture_front(w, h).size() != static_cast<size_t>(w) * static_cast<size_t>(h) * 4) __builtin_trap();
  }
  return 0;
}
