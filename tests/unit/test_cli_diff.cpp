// Diff: rg1 diff reads every number of a report by its path.
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/cli/commands.h"

TEST(Diff, FlattensEveryNumberByItsPath) {
  const nlohmann::json j = nlohmann::json::parse(
      R"({"cycles": 760065, "units": {"zunit": {"busy": 353462, "name": "z"}}, "flips": [{"vsync": 1}, {"vsync": 2}], "ok": true})");
  std::map<std::string, double> m;
  rg1::cli::flatten_numbers(j, "", m);
  EXPECT_EQ(m.size(), 4u);  // strings and booleans are not numbers
  EXPECT_EQ(m.at("cycles"), 760065);
  EXPECT_EQ(m.at("units.zunit.busy"), 353462);
  EXPECT_EQ(m.at("flips[1].vsync"), 2);
}

TEST(Diff, ConfigurationDifferencesComeFirst) {
  const std::string dir = ::testing::TempDir();
  const std::string a = dir + "/rg1_diff_a.json", b = dir + "/rg1_diff_b.json";
  std::ofstream(a) << R"({"version": "0.1.0", "scene_crc32": "0000abcd", "config": {"pipes": 1, "clock_mhz": 100.0},
                         "cycles": 1000, "wall_seconds": 0.5})";
  std::ofstream(b) << R"({"version": "0.1.0", "scene_crc32": "0000abcd", "config": {"pipes": 4, "clock_mhz": 100.0},
                         "cycles": 900, "wall_seconds": 0.4})";
  std::ostringstream out;
  rg1::cli::DiffArgs d;
  d.a = a;
  d.b = b;
  EXPECT_EQ(rg1::cli::diff_command(d, out), 0);
  const std::string text = out.str();
  const size_t pipes = text.find("config.pipes"), cycles = text.find("cycles");
  ASSERT_NE(pipes, std::string::npos) << text;
  ASSERT_NE(cycles, std::string::npos) << text;
  EXPECT_LT(pipes, cycles) << text;
  EXPECT_NE(text.find("1 configuration values differ of 4"), std::string::npos) << text;
  EXPECT_EQ(text.find("config.clock_mhz"), std::string::npos) << text;  // equal values are left out
  EXPECT_EQ(text.find("config.pipes", pipes + 1), std::string::npos) << "config values are not listed again as numbers\n" << text;
  EXPECT_NE(text.find("2 values differ of 2"), std::string::npos) << text;
}
