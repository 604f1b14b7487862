// ChipFile.*: chip configuration files, one test per rule a file can break, and the presets.
// Tunables.*: the registry every option, file, sweep and report is made from.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "sim/render/chip_file.h"
#include "sim/render/tunables.h"
#include "sim/scene/error.h"

namespace rg1::test {

namespace {

render::RenderOptions parse(const std::string& text) {
  render::RenderOptions o;
  render::parse_chip(text, "chip.json", o);
  return o;
}

// Expects `text` to be refused at line:column with a message containing `what`.
void expect_error(const std::string& text, int line, int column, const std::string& what) {
  try {
    parse(text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const scene::SceneError& e) {
    EXPECT_EQ(e.file(), "chip.json");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(ChipFile, SetsTheGivenKeysAndKeepsTheRest) {
  const render::RenderOptions o = parse(R"({"_comment": "x", "name": "n", "doc": "d", "clock_mhz": 66.5, "pipes": 2,
                                            "memory_bus_bits": 128, "memory_mib": 8, "vertex_cache_entries": 4})");
  const render::RenderOptions d;
  EXPECT_EQ(o.timing.core_clock_hz, 66.5e6);
  EXPECT_EQ(o.timing.pixel_pipes, 2u);
  EXPECT_EQ(o.timing.memory.bus_bytes, 16u);
  EXPECT_EQ(o.memory_bytes, 8u << 20);
  EXPECT_EQ(o.vertex_cache_entries, 4u);
  EXPECT_EQ(o.timing.memory.row_bytes, d.timing.memory.row_bytes);
  EXPECT_EQ(o.timing.cost.tnl_per_vertex, d.timing.cost.tnl_per_vertex);
}

TEST(ChipFile, SyntaxErrorHasItsPosition) { expect_error("{\n  \"pipes\": 2,\n}", 3, 1, ""); }
TEST(ChipFile, DuplicateKeyIsRefused) { expect_error("{\"pipes\": 2,\n \"pipes\": 4}", 2, 2, "pipes"); }
TEST(ChipFile, MustBeAnObject) { expect_error("[1, 2]", 1, 1, "a chip configuration is a JSON object"); }
TEST(ChipFile, UnknownKeySuggestsTheNearestName) {
  expect_error("{\n  \"clock_mz\": 50}", 2, 3, "unknown chip parameter 'clock_mz'; did you mean 'clock_mhz'?");
}
TEST(ChipFile, ValueMustBeANumber) {
  expect_error("{\"pipes\": \"four\"}", 1, 11, "pipes: expected a number (1, 2, 4), got the string \"four\"");
}
TEST(ChipFile, WholeNumberParameterRefusesAFraction) {
  expect_error("{\"batch_triangles\": 2.5}", 1, 21, "batch_triangles=2.5: out of range: expected a whole number in 1..4096");
}
TEST(ChipFile, OutOfRangeNamesParameterValueAndRange) {
  expect_error("{\"clock_mhz\": 2000}", 1, 15, "clock_mhz=2000: out of range: expected a number in 1..1000 MHz");
}
TEST(ChipFile, ValueMustBeOneOfTheAllowed) {
  expect_error("{\"pipes\": 3}", 1, 11, "pipes=3: out of range: expected one of 1, 2, 4");
}
TEST(ChipFile, RulesBetweenParametersAreChecked) {
  expect_error("{\"scanout_v_total\": 400}", 1, 1, "scanout_v_active=480 must be below scanout_v_total=400");
}
TEST(ChipFile, NameAndDocAreStrings) { expect_error("{\"name\": 7}", 1, 10, "name: expected a string"); }
TEST(ChipFile, UnknownPresetListsThePresets) {
  render::RenderOptions o;
  try {
    render::load_chip("rg1-999", o);
    ADD_FAILURE();
  } catch (const scene::SceneError& e) {
    EXPECT_NE(e.message().find("rg1-100, rg1-100-calibrated, rg1-125-4p, rg1-50"), std::string::npos) << e.what();
  }
  EXPECT_THROW(render::load_chip("/nonexistent/chip.json", o), scene::SceneError);
}

TEST(ChipFile, PresetsLoadByNameAndTheDefaultPresetIsTheDefault) {
  ASSERT_EQ(render::chip_presets(), (std::vector<std::string>{"rg1-100", "rg1-100-calibrated", "rg1-125-4p", "rg1-50"}));
  render::RenderOptions def;
  render::load_chip("rg1-100", def);
  EXPECT_EQ(render::config_json(def), render::config_json(render::RenderOptions{}));
  render::RenderOptions hi;
  render::load_chip("rg1-125-4p", hi);
  EXPECT_EQ(hi.timing.core_clock_hz, 125e6);
  EXPECT_EQ(hi.timing.pixel_pipes, 4u);
  EXPECT_EQ(hi.timing.memory.bus_bytes, 16u);
  render::RenderOptions lo;
  render::load_chip("rg1-50", lo);
  EXPECT_EQ(lo.timing.core_clock_hz, 50e6);
  EXPECT_EQ(lo.timing.memory.bus_bytes, 8u);
}

TEST(Tunables, NamesAreUniqueAndDefaultsLieInTheirRanges) {
  std::set<std::string> names;
  const render::RenderOptions d;
  for (const render::Tunable& t : render::tunables()) {
    EXPECT_TRUE(names.insert(t.name).second) << t.name;
    const double v = t.get(d);
    render::RenderOptions o;
    EXPECT_NO_THROW(t.set(o, v)) << t.name << " default " << v << " outside " << t.range_text();
    EXPECT_EQ(t.get(o), v) << t.name;  // written to read back unchanged
    EXPECT_THROW(t.set(o, t.max + 1), std::invalid_argument) << t.name;
    EXPECT_THROW(t.set(o, t.min - 1), std::invalid_argument) << t.name;
  }
  // The options rg1 render had before the registry keep their names.
  for (const char* n : {"clock_mhz", "pipes", "memory_mib", "batch_triangles"}) EXPECT_TRUE(render::find_tunable(n)) << n;
  EXPECT_EQ(render::find_tunable("clock_mhz")->option(), "--clock-mhz");
}

TEST(Tunables, EveryTimingParameterIsInTheRegistry) {
  // Changing each tunable must change exactly one field of the options: no two share a field,
  // and the config section then differs in that key alone.
  const nlohmann::json base = render::config_json(render::RenderOptions{});
  EXPECT_EQ(base.size(), render::tunables().size());
  for (const render::Tunable& t : render::tunables()) {
    render::RenderOptions o;
    const double other = t.allowed.empty() ? (t.get(o) == t.min ? t.max : t.min) : t.allowed.front() == t.get(o) ? t.allowed.back() : t.allowed.front();
    t.set(o, other);
    const nlohmann::json j = render::config_json(o);
    int changed = 0;
    for (auto it = j.begin(); it != j.end(); ++it) changed += it.value() != base[it.key()];
    EXPECT_EQ(changed, 1) << t.name;
  }
  // TimingConfig's fields, counted by hand against the struct (rtl_model/sc/timing_config.h):
  // 6 chip-level (all but memory_clock_hz and trace_interval_cycles, which is instrumentation),
  // 23 cost, 7 memory plus its clock, 4 bus, 4 scanout; plus memory size and the vertex cache.
  EXPECT_EQ(render::tunables().size(), 6u + 23u + 8u + 4u + 4u + 2u);
}

TEST(Tunables, SetTextChecksTypeAndRange) {
  render::RenderOptions o;
  render::set_tunable(o, "memory_clock_mhz=133");
  EXPECT_EQ(o.timing.memory_clock_hz, 133e6);
  try {
    render::set_tunable(o, "cost_tnl_per_vertex", "12x");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "cost_tnl_per_vertex=12x: expected a whole number in 0..1000");
  }
  try {
    render::set_tunable(o, "memory_row_bytes=3000");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("memory_row_bytes=3000: out of range"), std::string::npos) << e.what();
  }
  EXPECT_THROW(render::set_tunable(o, "colour=1"), std::invalid_argument);
  EXPECT_THROW(render::set_tunable(o, "pipes"), std::invalid_argument);
}

}  // namespace rg1::test
