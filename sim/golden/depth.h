// Depth formats and the eight compare functions (docs/arithmetic.md, "Depth").
//
// Every format is held in a double per sample: Z16 and Z24 as their exact integers, Z32F as the
// binary32 value, the ideal depth as it is. The compare is then one code path for all.
#pragma once

#include "sim/scene/scene.h"

namespace rg1::golden {

enum class DepthStore { Z16, Z24, Z32F, Exact };

// The largest stored value (Z16: 65535, Z24: 2^24 - 1, floats: 1).
double depth_full_scale(DepthStore s);

// The clear depth in the stored representation (integers: round half up of clear * scale).
double depth_clear_value(DepthStore s, double clear_depth);

// An exact window depth quantised directly to the format (Ideal mode with a depth override).
double depth_quantise(DepthStore s, double zw);

// `new FUNC old`.
bool depth_passes(scene::DepthFunc f, double z_new, double z_old);

}  // namespace rg1::golden
