#include "sim/compare/report_json.h"

#include <cmath>

namespace rg1 {
namespace {

// nlohmann would also dump a non-finite double as null, but only at dump() time; making it
// explicit keeps the json value itself honest for code that inspects it before dumping.
nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json channel_json(const ChannelStats& s) {
  return {{"max_abs", s.max_abs}, {"mean_abs", s.mean_abs}};
}

nlohmann::json region_json(const RegionStats& s) {
  return {{"pixels", s.pixels},
          {"mean_abs_error", s.mean_abs_error},
          {"max_abs_error", s.max_abs_error},
          {"differing_pixels", s.differing_pixels}};
}

}  // namespace

nlohmann::json to_json(const Comparison& c) {
  nlohmann::json j;
  j["width"] = c.width;
  j["height"] = c.height;
  j["identical"] = c.identical();
  j["threshold"] = c.threshold;
  j["edge_threshold"] = c.edge_threshold;
  j["psnr_db"] = number_or_null(c.psnr_db);
  j["max_abs_error"] = c.max_abs_error;
  j["mean_abs_error"] = c.mean_abs_error;
  j["ssim"] = number_or_null(c.ssim);
  j["differing_pixels"] = c.differing_pixels;
  j["pixels_over_threshold"] = c.pixels_over_threshold;
  j["per_channel"] = {{"r", channel_json(c.r)}, {"g", channel_json(c.g)}, {"b", channel_json(c.b)}};
  j["edges"] = region_json(c.edges);
  j["interiors"] = region_json(c.interiors);
  return j;
}

}  // namespace rg1
