// The registry of tunables: every parameter of the chip model, declared once with its name,
// type, unit, range and doc line. The rg1 options (--clock-mhz, --pipes, ...), --set key=value,
// the sweep's chip parameters, chip configuration files (chips/*.json), the report's `config`
// section and the table in docs/exploration.md are all made from this one list, so a parameter
// added here is settable, sweepable, recorded and documented everywhere at once.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/render/render.h"

namespace rg1::render {

struct Tunable {
  enum class Type { Int, Real };
  const char* name;   // snake_case: the --set key, the config-file key, the sweep axis
  Type type;
  const char* unit;   // "MHz", "cycles", "bytes", ... or "" for a plain count
  double min, max;    // inclusive range of the value as written (in `unit`)
  std::vector<double> allowed;  // when not empty, the only values taken (e.g. pipes 1, 2, 4)
  double scale;       // stored = written * scale (MHz to Hz, MiB to bytes, bits to bytes)
  const char* group;  // the table's section: chip, memory, cost, host bus, scanout
  const char* doc;
  // Where the value lives in RenderOptions; exactly one is set.
  uint32_t& (*u32)(RenderOptions&) = nullptr;
  double& (*real)(RenderOptions&) = nullptr;

  std::string option() const;           // "--clock-mhz"
  std::string range_text() const;       // "1..1000" or "1, 2, 4"
  double get(const RenderOptions& o) const;  // the value as written, in `unit`
  // Checks the range and stores; throws std::invalid_argument naming parameter, value and range.
  void set(RenderOptions& o, double written) const;
  nlohmann::json to_json(const RenderOptions& o) const;  // an integer for Int, else a double
};

const std::vector<Tunable>& tunables();
const Tunable* find_tunable(const std::string& name);  // nullptr when unknown
// "clock_mhz, memory_mib, ..." for messages that list what is known.
std::string tunable_names();

// Parses `text` as the tunable's type (a whole number for Int, a finite number for Real) and
// sets it; throws std::invalid_argument "NAME=TEXT: expected ... in RANGE" when it is unknown,
// malformed or out of range.
void set_tunable(RenderOptions& o, const std::string& name, const std::string& text);
// "key=value" as given to --set.
void set_tunable(RenderOptions& o, const std::string& key_value);

// Checks rules that tie parameters together (a visible line count below the frame's, memory
// clock not above the core's times 4, ...); throws std::invalid_argument naming them.
void check_tunables(const RenderOptions& o);

// Every tunable's effective value, {"clock_mhz": 100, ...}, sorted by name: the report's
// `config` section and the body of a chip configuration file.
nlohmann::json config_json(const RenderOptions& o);

// The Markdown table of docs/exploration.md between its markers: name, option, type, unit,
// default, range, doc, grouped.
std::string tunables_markdown();

}  // namespace rg1::render
