// Trimming a capture to a range that starts mid-stream: records [begin, end) of a capture,
// preceded by a prologue that puts a freshly reset chip into the state the whole stream had
// left it in at `begin`, so the trimmed capture replays to the same image and state at `end`.
//
// The state at `begin` is the architectural one, taken from the functional chip after it ran
// records [0, begin) (every fidelity executes the same commands to the same memory and
// registers; only time differs): every word of video memory that is not 0 (the reset value),
// every FIFO-path state register (docs/registers.md, the commands excepted), INT_ENABLE,
// FENCE_DONE, and which buffer of the flip chain is on display. The prologue writes
//   1. the state registers, FB_FORMAT without AA (a swap with AA on would resolve into memory);
//   2. as many CMD_SWAP (interval 0) as it takes the chain from buffer 0 to the one on display;
//   3. the memory words, over whatever the swaps touched;
//   4. FB_FORMAT as it was, CMD_FENCE with the last fence value, INT_ENABLE; then COUNTER_RESET,
//      so the counters at the end count the range alone;
// with a STATUS read before every 512 FIFO writes (the credit rule the validator checks). The
// prologue is then run on a fresh functional chip, which fills in what its reads return, and the
// state it leaves is compared with the target: a prologue that would not reproduce the state
// is an error here, not a wrong replay later.
//
// The trimmed capture's header says so ("trimmed": {"from", "to", "of", "prologue"}); its
// records keep their recorded times but the prologue takes none, so it replays untimed.
#pragma once

#include <cstddef>

#include "sim/capture/capture.h"

namespace rg1::capture {

// Throws CaptureError (naming `path`) when begin > end or end is past the capture.
Capture trim_range(const Capture& c, size_t begin, size_t end, const std::string& path);

// How many records of a trimmed capture set up its state (0 for any other capture).
size_t prologue_records(const Capture& c);

}  // namespace rg1::capture
