// Compare.Json*, Compare.Cli*: sim/compare/report_json.h and sim/compare/compare_cli.h.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/compare/compare_cli.h"
#include "sim/compare/metrics.h"
#include "sim/compare/png_io.h"
#include "sim/compare/report_json.h"
#include "tests/unit/compare_test_support.h"

namespace rg1 {
namespace {

using testing_support::TempFile;
using testing_support::filled;
using testing_support::set_rgb;

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// ---- JSON --------------------------------------------------------------------------------------

TEST(Compare, JsonHasEveryKeyWithTheComparisonsValues) {
  const Image a = filled(10, 10, 100, 100, 100);
  Image b = a;
  set_rgb(b, 2, 3, 103, 100, 100);
  const Comparison c = compare(a, b);
  const nlohmann::json j = to_json(c);
  for (const char* key : {"width", "height", "identical", "threshold", "edge_threshold",
                          "psnr_db", "max_abs_error", "mean_abs_error", "ssim",
                          "differing_pixels", "pixels_over_threshold", "per_channel", "edges",
                          "interiors"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["width"], 10);
  EXPECT_EQ(j["identical"], false);
  EXPECT_EQ(j["max_abs_error"], 3);
  EXPECT_DOUBLE_EQ(j["mean_abs_error"].get<double>(), c.mean_abs_error);
  EXPECT_DOUBLE_EQ(j["psnr_db"].get<double>(), c.psnr_db);
  EXPECT_DOUBLE_EQ(j["ssim"].get<double>(), c.ssim);
  EXPECT_EQ(j["differing_pixels"], 1);
  EXPECT_EQ(j["pixels_over_threshold"], 1);
  EXPECT_EQ(j["per_channel"]["r"]["max_abs"], 3.0);
  EXPECT_EQ(j["per_channel"]["g"]["max_abs"], 0.0);
  EXPECT_DOUBLE_EQ(j["per_channel"]["r"]["mean_abs"].get<double>(), 3.0 / 100);
  EXPECT_EQ(j["interiors"]["pixels"], 100);
  EXPECT_EQ(j["interiors"]["max_abs_error"], 3);
  EXPECT_EQ(j["interiors"]["differing_pixels"], 1);
  EXPECT_EQ(j["edges"]["pixels"], 0);
  // And it survives a text round trip.
  EXPECT_EQ(nlohmann::json::parse(j.dump()), j);
}

TEST(Compare, JsonWritesInfinitePsnrAsNull) {
  const Image a = filled(4, 4, 1, 2, 3);
  const nlohmann::json j = to_json(compare(a, a));
  EXPECT_TRUE(j["psnr_db"].is_null());
  EXPECT_EQ(j["identical"], true);
  EXPECT_EQ(j["ssim"], 1.0);
  EXPECT_TRUE(contains(j.dump(), "\"psnr_db\":null")) << j.dump();
}

// ---- compare_main ------------------------------------------------------------------------------

struct CliFiles {
  TempFile a{"a.png"}, b{"b.png"}, diff{"diff.png"};
  CliFiles() {
    Image ia = filled(12, 8, 40, 40, 40);
    Image ib = ia;
    set_rgb(ib, 6, 4, 43, 40, 40);
    write_png(a.path(), ia);
    write_png(b.path(), ib);
  }
};

TEST(Compare, CliPrintsTable) {
  CliFiles f;
  std::ostringstream out;
  EXPECT_EQ(compare_main(f.a.path(), f.b.path(), std::nullopt, 1, out), 0);
  const std::string s = out.str();
  for (const char* needle : {"PSNR", "SSIM", "max abs error", "3 LSB", "mean abs error",
                             "differing pixels", "pixels over threshold (> 1 LSB)", "edges",
                             "interiors", "differ: 1 of 96 pixels"}) {
    EXPECT_TRUE(contains(s, needle)) << "missing '" << needle << "' in:\n" << s;
  }
  EXPECT_TRUE(contains(s, f.a.path()) && contains(s, f.b.path())) << s;
  EXPECT_FALSE(contains(s, "diff map")) << s;
}

TEST(Compare, CliLongPathsAreNotCut) {
  CliFiles f;
  std::string dir = ::testing::TempDir();
  for (int i = 0; i < 400; ++i) dir += "./";
  const std::string a = dir + f.a.path().substr(::testing::TempDir().size());
  ASSERT_GT(a.size(), 800u);
  std::ostringstream out;
  EXPECT_EQ(compare_main(a, f.b.path(), std::nullopt, 1, out), 0);
  EXPECT_TRUE(contains(out.str(), a + "  12x8\n")) << out.str();
}

TEST(Compare, CliIdenticalSaysSo) {
  CliFiles f;
  std::ostringstream out;
  EXPECT_EQ(compare_main(f.a.path(), f.a.path(), std::nullopt, 1, out), 0);
  EXPECT_TRUE(contains(out.str(), "identical")) << out.str();
  EXPECT_TRUE(contains(out.str(), "inf")) << out.str();
}

TEST(Compare, CliWritesDiffMap) {
  CliFiles f;
  std::ostringstream out;
  ASSERT_EQ(compare_main(f.a.path(), f.b.path(), f.diff.path(), 1, out), 0) << out.str();
  EXPECT_TRUE(contains(out.str(), "diff map")) << out.str();
  const Image m = read_png(f.diff.path());
  ASSERT_EQ(m.width, 12);
  ASSERT_EQ(m.height, 8);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 12; ++x) {
      const uint8_t* p = m.at(x, y);
      if (x == 6 && y == 4) {
        EXPECT_EQ(p[0], 255);  // the only error is the maximum: red
        EXPECT_EQ(p[1], 0);
      } else {
        EXPECT_EQ(p[0] | p[1] | p[2], 0) << x << "," << y;
      }
    }
  }
}

TEST(Compare, CliJson) {
  CliFiles f;
  std::ostringstream out;
  ASSERT_EQ(compare_main(f.a.path(), f.b.path(), f.diff.path(), 2, out, true), 0) << out.str();
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["max_abs_error"], 3);
  EXPECT_EQ(j["threshold"], 2);
  EXPECT_EQ(j["pixels_over_threshold"], 1);
  EXPECT_EQ(j["reference"], f.a.path());
  EXPECT_EQ(j["test"], f.b.path());
  EXPECT_EQ(j["diff_map"], f.diff.path());
  EXPECT_EQ(j["diff_full_scale"], 3);
  EXPECT_TRUE(j["edges"].is_object());
}

TEST(Compare, CliMissingFileReturnsOneAndNamesIt) {
  CliFiles f;
  const std::string missing = ::testing::TempDir() + "rg1_no_such_dir_xyz/x.png";
  std::ostringstream out;
  EXPECT_EQ(compare_main(f.a.path(), missing, std::nullopt, 1, out), 1);
  EXPECT_TRUE(contains(out.str(), "rg1 compare: error: ")) << out.str();
  EXPECT_TRUE(contains(out.str(), missing)) << out.str();
  std::ostringstream jout;
  EXPECT_EQ(compare_main(missing, f.b.path(), std::nullopt, 1, jout, true), 1);
  const nlohmann::json j = nlohmann::json::parse(jout.str());
  EXPECT_TRUE(contains(j["error"].get<std::string>(), missing)) << jout.str();
}

TEST(Compare, CliSizeMismatchReturnsOne) {
  CliFiles f;
  TempFile small("small.png");
  write_png(small.path(), filled(5, 3, 0, 0, 0));
  std::ostringstream out;
  EXPECT_EQ(compare_main(f.a.path(), small.path(), std::nullopt, 1, out), 1);
  EXPECT_TRUE(contains(out.str(), "12x8")) << out.str();
  EXPECT_TRUE(contains(out.str(), "5x3")) << out.str();
}

TEST(Compare, CliRejectsBadThresholdAndUnwritableDiff) {
  CliFiles f;
  std::ostringstream out;
  EXPECT_EQ(compare_main(f.a.path(), f.b.path(), std::nullopt, -1, out), 1);
  EXPECT_TRUE(contains(out.str(), "--threshold must be between 0 and 255")) << out.str();
  std::ostringstream out_high;
  EXPECT_EQ(compare_main(f.a.path(), f.b.path(), std::nullopt, 256, out_high), 1);
  std::ostringstream out2;
  const std::string bad_diff = ::testing::TempDir() + "rg1_no_such_dir_xyz/d.png";
  EXPECT_EQ(compare_main(f.a.path(), f.b.path(), bad_diff, 1, out2), 1);
  EXPECT_TRUE(contains(out2.str(), bad_diff)) << out2.str();
}

}  // namespace
}  // namespace rg1
