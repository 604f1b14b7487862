#include "sim/golden/depth.h"

#include <cmath>

#include "sim/golden/numeric.h"

namespace rg1::golden {

double depth_full_scale(DepthStore s) {
  switch (s) {
    case DepthStore::Z16: return 65535.0;
    case DepthStore::Z24: return 16777215.0;
    default: return 1.0;
  }
}

double depth_quantise(DepthStore s, double zw) {
  switch (s) {
    case DepthStore::Z16:
    case DepthStore::Z24:
      return static_cast<double>(round_half_up(clamp01(zw) * depth_full_scale(s)));
    case DepthStore::Z32F:
      return static_cast<double>(static_cast<float>(clamp01(zw)));
    case DepthStore::Exact:
      break;
  }
  return zw;
}

double depth_clear_value(DepthStore s, double clear_depth) {
  if (s == DepthStore::Exact) return clamp01(clear_depth);
  return depth_quantise(s, clear_depth);
}

bool depth_passes(scene::DepthFunc f, double z_new, double z_old) {
  using scene::DepthFunc;
  switch (f) {
    case DepthFunc::Never: return false;
    case DepthFunc::Less: return z_new < z_old;
    case DepthFunc::Equal: return z_new == z_old;
    case DepthFunc::LessEqual: return z_new <= z_old;
    case DepthFunc::Greater: return z_new > z_old;
    case DepthFunc::NotEqual: return z_new != z_old;
    case DepthFunc::GreaterEqual: return z_new >= z_old;
    case DepthFunc::Always: return true;
  }
  return false;
}

}  // namespace rg1::golden
