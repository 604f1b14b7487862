// JSON form of a Comparison, for scripts and CI reports.
#pragma once

#include <nlohmann/json.hpp>

#include "sim/compare/metrics.h"

namespace rg1 {

// Keys: width, height, identical, threshold, edge_threshold, psnr_db, max_abs_error,
// mean_abs_error, ssim, differing_pixels, pixels_over_threshold,
// per_channel {r, g, b: {max_abs, mean_abs}},
// edges / interiors {pixels, mean_abs_error, max_abs_error, differing_pixels}.
// psnr_db is null when the images are identical (PSNR +infinity): JSON has no infinity, and a
// large sentinel number could be mistaken for a measurement. Any other non-finite value is
// written as null as well.
nlohmann::json to_json(const Comparison& c);

}  // namespace rg1
