// Regs: the generated header and decode table agree with rg1_regs.json, read here with an
// independent JSON parser.
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rg1/regs.h"
#include "rtl_model/regs/reg_info.h"

using namespace rg1::regs;

namespace {
nlohmann::json spec() {
  std::ifstream f(std::string(RG1_SOURCE_DIR) + "/rtl_model/regs/rg1_regs.json");
  return nlohmann::json::parse(f);
}
uint32_t num(const nlohmann::json& v) { return static_cast<uint32_t>(std::stoul(v.get<std::string>(), nullptr, 0)); }
}  // namespace

TEST(Regs, TableMatchesSpec) {
  const nlohmann::json s = spec();
  std::map<uint32_t, const RegInfo*> by_addr;
  for (uint32_t i = 0; i < kRegTableSize; ++i) by_addr[kRegTable[i].addr] = &kRegTable[i];
  size_t words = 0;
  for (const auto& r : s["registers"]) {
    const uint32_t count = r.value("count", 1u);
    for (uint32_t i = 0; i < count; ++i) {
      const uint32_t addr = num(r["offset"]) + 4 * i;
      ASSERT_TRUE(by_addr.count(addr)) << r["name"];
      const RegInfo& e = *by_addr[addr];
      EXPECT_EQ(e.reset, r.contains("reset") ? num(r["reset"]) : 0u) << e.name;
      EXPECT_EQ(e.path == Path::kFifo, r["path"] == "fifo") << e.name;
      EXPECT_EQ(e.is_float, r.value("type", "u32") == "f32") << e.name;
      EXPECT_EQ(e.field_count, r.contains("fields") ? r["fields"].size() : 0u) << e.name;
      ++words;
    }
  }
  for (const auto& a : s["arrays"]) words += a["count"].get<size_t>() * [&] {
    size_t n = 0;
    for (const auto& r : a["registers"]) n += r.value("count", 1u);
    return n;
  }();
  words += s["counters"]["list"].size();
  EXPECT_EQ(words, kRegTableSize);
}

TEST(Regs, HeaderMatchesSpec) {
  const nlohmann::json s = spec();
  std::map<std::string, uint32_t> off;
  for (const auto& r : s["registers"]) off[r["name"]] = num(r["offset"]);
  EXPECT_EQ(off["STATUS"], STATUS);
  EXPECT_EQ(off["MODELVIEW"], MODELVIEW);
  EXPECT_EQ(off["CMD_DRAW"], CMD_DRAW);
  EXPECT_EQ(off["FOG_CTRL"], FOG_CTRL);
  EXPECT_EQ(num(s["arrays"][0]["base"]), LIGHT_BASE);
  EXPECT_EQ(num(s["arrays"][0]["stride"]), LIGHT_STRIDE);
  EXPECT_EQ(num(s["counters"]["base"]), COUNTER_BASE);
  EXPECT_EQ(s["counters"]["list"].size(), COUNTER_COUNT);
  EXPECT_EQ(std::string(counter_name(Counter::Z_FAILED)), "z_failed");
  // A field: RENDER_CTRL.DEPTH_FUNC is "7:5".
  EXPECT_EQ(render_ctrl::DEPTH_FUNC.shift, 5u);
  EXPECT_EQ(render_ctrl::DEPTH_FUNC.width, 3u);
  EXPECT_EQ(static_cast<uint32_t>(render_ctrl::DepthFunc::LEQUAL), 3u);
}

TEST(Regs, RuleChecks) {
  const RegInfo* stride = nullptr;
  for (uint32_t i = 0; i < kRegTableSize; ++i)
    if (std::string(kRegTable[i].name) == "VB_STRIDE") stride = &kRegTable[i];
  ASSERT_NE(stride, nullptr);
  EXPECT_EQ(check_value(*stride, 24), nullptr);
  EXPECT_STREQ(check_value(*stride, 20), "min");
  EXPECT_STREQ(check_value(*stride, 26), "align");
}
