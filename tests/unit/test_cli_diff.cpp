// Diff: rg1 diff reads every number of a report by its path.
#include <map>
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
