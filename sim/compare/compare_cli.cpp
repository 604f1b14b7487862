#include "sim/compare/compare_cli.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/compare/metrics.h"
#include "sim/compare/png_io.h"
#include "sim/compare/report_json.h"

namespace rg1 {
namespace {

// Sized to fit, because paths in the table may be as long as the file system allows.
__attribute__((format(printf, 1, 2))) std::string strprintf(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list measure;
  va_copy(measure, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, measure);
  va_end(measure);
  std::string out(n > 0 ? static_cast<size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(out.data(), out.size() + 1, fmt, args);
  va_end(args);
  return out;
}

std::string percent_of(int count, long long total) {
  if (total <= 0) return "";
  return strprintf("  (%.3f %%)", 100.0 * count / static_cast<double>(total));
}

void print_table(const Comparison& c, const std::string& a_path, const std::string& b_path,
                 const std::optional<std::string>& diff_out, std::ostream& out) {
  const long long pixels = static_cast<long long>(c.width) * c.height;
  out << strprintf("reference  %s  %dx%d\n", a_path.c_str(), c.width, c.height);
  out << strprintf("test       %s  %dx%d\n", b_path.c_str(), c.width, c.height);
  if (c.identical()) {
    out << "result     identical in RGB (alpha is not compared)\n\n";
  } else {
    out << strprintf("result     differ: %d of %lld pixels%s\n\n", c.differing_pixels, pixels,
                  percent_of(c.differing_pixels, pixels).c_str());
  }

  out << strprintf("%-34s %s\n", "metric", "value");
  out << strprintf("%-34s %s\n", "PSNR (RGB, peak 255)",
                std::isinf(c.psnr_db) ? "inf (identical)" : strprintf("%.2f dB", c.psnr_db).c_str());
  out << strprintf("%-34s %.6f\n", "SSIM (luma, 11x11 Gaussian)", c.ssim);
  out << strprintf("%-34s %d LSB\n", "max abs error", c.max_abs_error);
  out << strprintf("%-34s %.6f LSB\n", "mean abs error", c.mean_abs_error);
  out << strprintf("%-34s %d%s\n", "differing pixels", c.differing_pixels,
                percent_of(c.differing_pixels, pixels).c_str());
  out << strprintf("%-34s %d%s\n", strprintf("pixels over threshold (> %d LSB)", c.threshold).c_str(),
                c.pixels_over_threshold, percent_of(c.pixels_over_threshold, pixels).c_str());
  out << "\n";

  out << strprintf("%-10s %9s %12s\n", "channel", "max abs", "mean abs");
  const ChannelStats* channels[3] = {&c.r, &c.g, &c.b};
  const char* names[3] = {"R", "G", "B"};
  for (int i = 0; i < 3; ++i) {
    out << strprintf("%-10s %9.0f %12.6f\n", names[i], channels[i]->max_abs, channels[i]->mean_abs);
  }
  out << "\n";

  out << strprintf("%-10s %10s %10s %9s %12s\n", "region", "pixels", "differing", "max abs",
                "mean abs");
  const RegionStats* regions[2] = {&c.edges, &c.interiors};
  const char* region_names[2] = {"edges", "interiors"};
  for (int i = 0; i < 2; ++i) {
    out << strprintf("%-10s %10d %10d %9d %12.6f\n", region_names[i], regions[i]->pixels,
                  regions[i]->differing_pixels, regions[i]->max_abs_error,
                  regions[i]->mean_abs_error);
  }
  out << strprintf("(edge pixel: some 8-neighbour in the reference is more than %d LSB away in a "
                "channel)\n",
                c.edge_threshold);

  if (diff_out) {
    out << "\n";
    if (c.max_abs_error == 0) {
      out << strprintf("diff map   %s  (all black: no differences)\n", diff_out->c_str());
    } else {
      out << strprintf("diff map   %s  (black = equal; log scale: blue = 1 LSB, cyan, green, yellow, "
                    "red = %d LSB)\n",
                    diff_out->c_str(), c.max_abs_error);
    }
  }
}

}  // namespace

int compare_main(const std::string& a_path, const std::string& b_path,
                 const std::optional<std::string>& diff_out, int threshold, std::ostream& out,
                 bool json) {
  try {
    if (threshold < 0 || threshold > 255) {
      throw std::invalid_argument("--threshold must be between 0 and 255, got " +
                                  std::to_string(threshold));
    }
    const Image a = read_png(a_path);
    const Image b = read_png(b_path);
    if (a.width != b.width || a.height != b.height) {
      throw std::invalid_argument("image sizes differ: " + a_path + " is " +
                                  std::to_string(a.width) + "x" + std::to_string(a.height) +
                                  ", " + b_path + " is " + std::to_string(b.width) + "x" +
                                  std::to_string(b.height));
    }
    const Comparison c = compare(a, b, threshold);
    if (diff_out) write_png(*diff_out, diff_heat_map(a, b));

    if (json) {
      nlohmann::json j = to_json(c);
      j["reference"] = a_path;
      j["test"] = b_path;
      j["diff_map"] = diff_out ? nlohmann::json(*diff_out) : nlohmann::json(nullptr);
      j["diff_full_scale"] = c.max_abs_error;
      out << j.dump(2) << "\n";
    } else {
      print_table(c, a_path, b_path, diff_out, out);
    }
    return 0;
  } catch (const std::exception& e) {
    if (json) {
      out << nlohmann::json{{"error", e.what()}}.dump(2) << "\n";
    } else {
      out << "rg1 compare: error: " << e.what() << "\n";
    }
    return 1;
  }
}

}  // namespace rg1
