// Every bound on what RG-1 reads: one declaration per quantity, used by the scene loader, the
// OBJ reader, the capture reader, the driver's callers and the tool, and listed in
// docs/robustness.md. Limits that are the chip's own come from the register spec
// (rtl_model/regs/rg1_regs.json, generated into rg1/regs.h), so a spec change moves them all.
//
// The bounds keep the golden model's and the chip's time and memory finite for any accepted
// input: a scene is at most kMaxSceneTriangles triangles on at most kMaxViewport^2 pixels for
// at most kMaxFrames frames, and no reader holds more than its file limit in memory.
#pragma once

#include <cstdint>

#include "rg1/regs.h"
#include "rg1/regs_limits.h"

namespace rg1::limits {

// The render target: FB_SIZE's "max" rules. Width and height share one limit.
constexpr int kMaxViewport = static_cast<int>(regs::fb_size::WIDTH_MAX);
static_assert(regs::fb_size::WIDTH_MAX == regs::fb_size::HEIGHT_MAX, "one viewport limit for both axes");

// Display buffers, i.e. frames in flight: BUFFER_COUNT's "min" and "max" rules (double or triple
// buffering).
constexpr int kMinBuffers = static_cast<int>(regs::buffer_count::MIN);
constexpr int kMaxBuffers = static_cast<int>(regs::buffer_count::MAX);

// Vertical blanks a SWAP waits for: CMD_SWAP.INTERVAL's range (0 flips at once and tears).
constexpr int kMaxSwapInterval = static_cast<int>(regs::cmd_swap::INTERVAL.mask() >> regs::cmd_swap::INTERVAL.shift);

// Video memory: the aperture of the MEMORY window (a board has 1 MiB to all of it).
constexpr uint32_t kMaxMemoryBytes = regs::MEMORY_SIZE;
constexpr int kMaxMemoryMib = static_cast<int>(kMaxMemoryBytes >> 20);

// Scene files (docs/scene-format.md).
constexpr uint64_t kMaxSceneFileBytes = 64ull << 20;  // inline meshes make scenes large
constexpr int kMaxJsonDepth = 200;                    // nesting; keeps the recursive reader's stack small
constexpr int kMaxFrames = 1000000;
constexpr int kMaxLights = static_cast<int>(regs::LIGHT_COUNT);
constexpr int kMaxJitter = static_cast<int>(regs::JITTER_COUNT);
constexpr int kMaxTessellation = 1024;  // built-in mesh segments, rings, subdivisions

// OBJ files. A face is fan-triangulated, so kMaxFaceCorners bounds the triangles of one face; a
// mesh has at most kMaxObjElements positions, normals and texture coordinates each.
constexpr uint64_t kMaxObjFileBytes = 512ull << 20;
constexpr int kMaxObjElements = 1 << 22;  // 4 194 304
constexpr int kMaxFaceCorners = 256;

// The whole scene: triangles over all objects (an object instancing a mesh counts its mesh
// again), what the golden model rasterises per frame. The largest built-in sphere (1024 x 1024)
// is 2 million triangles.
constexpr uint64_t kMaxSceneTriangles = 1ull << 22;  // 4 194 304

// Captures (docs/capture.md): 20-byte records, so about 53 million accesses.
constexpr uint64_t kMaxCaptureFileBytes = 1ull << 30;

}  // namespace rg1::limits
