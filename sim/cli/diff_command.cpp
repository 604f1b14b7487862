// rg1 diff: two JSON reports (rg1 render, rg1 replay, rg1 quality) side by side: every number
// that differs, with its change, so two runs of a sweep or a before/after of a change read as
// one table.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include <fmt/printf.h>
#include <nlohmann/json.hpp>

#include "sim/cli/commands.h"
#include "sim/cli/subcommand.h"

namespace rg1::cli {

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot open " + path);
  try {
    return nlohmann::json::parse(f);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path + ": not a JSON report: " + e.what());
  }
}

}  // namespace

void flatten_numbers(const nlohmann::json& j, const std::string& at, std::map<std::string, double>& out) {
  if (j.is_number()) {
    out[at] = j.get<double>();
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) flatten_numbers(it.value(), at.empty() ? it.key() : at + "." + it.key(), out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) flatten_numbers(j[i], at + "[" + std::to_string(i) + "]", out);
  }
}

namespace {

std::string value_text(const nlohmann::json& v) { return v.is_null() ? "-" : v.is_string() ? v.get<std::string>() : v.dump(); }

// What produced the two reports comes first: the chip configuration (every tunable), the
// project version and the input's CRC-32. Returns how many of them differ.
int diff_provenance(const nlohmann::json& ja, const nlohmann::json& jb, const DiffArgs& d, std::ostream& out) {
  std::map<std::string, std::pair<nlohmann::json, nlohmann::json>> rows;
  for (const char* key : {"version", "scene_crc32", "capture_crc32"})
    if (ja.contains(key) || jb.contains(key)) rows[key] = {ja.value(key, nlohmann::json()), jb.value(key, nlohmann::json())};
  const nlohmann::json ca = ja.value("config", nlohmann::json::object()), cb = jb.value("config", nlohmann::json::object());
  for (auto it = ca.begin(); it != ca.end(); ++it) rows["config." + it.key()].first = it.value();
  for (auto it = cb.begin(); it != cb.end(); ++it) rows["config." + it.key()].second = it.value();
  if (ca.empty() != cb.empty()) out << fmt::sprintf("(only one report has a config section: made before rg1 recorded it)\n");
  int differing = 0;
  out << fmt::sprintf("%-48s %16s %16s\n", "configuration", d.a.c_str(), d.b.c_str());
  for (const auto& [k, v] : rows) {
    const bool same = v.first == v.second;
    if (!same) ++differing;
    if (same && !d.all) continue;
    out << fmt::sprintf("%-48s %16s %16s\n", k.c_str(), value_text(v.first).c_str(), value_text(v.second).c_str());
  }
  out << fmt::sprintf("%d configuration values differ of %zu\n\n", differing, rows.size());
  return differing;
}

}  // namespace

int diff_command(const DiffArgs& d, std::ostream& out) {
  const nlohmann::json ja = read_json(d.a), jb = read_json(d.b);
  diff_provenance(ja, jb, d, out);
  std::map<std::string, double> a, b;
  flatten_numbers(ja, "", a);
  flatten_numbers(jb, "", b);
  for (auto* m : {&a, &b})
    for (auto it = m->begin(); it != m->end();) it = it->first.rfind("config.", 0) == 0 ? m->erase(it) : std::next(it);
  std::map<std::string, bool> keys;
  for (const auto& [k, v] : a) keys[k] = true;
  for (const auto& [k, v] : b) keys[k] = true;
  out << fmt::sprintf("%-48s %16s %16s %12s %9s\n", "value", d.a.c_str(), d.b.c_str(), "change", "%");
  int differing = 0;
  for (const auto& [k, unused] : keys) {
    (void)unused;
    if (!d.filter.empty() && k.find(d.filter) == std::string::npos) continue;
    const bool in_a = a.count(k) != 0, in_b = b.count(k) != 0;
    const double va = in_a ? a[k] : NAN, vb = in_b ? b[k] : NAN;
    const bool same = in_a && in_b && va == vb;
    if (same && !d.all) continue;
    if (!same) ++differing;
    std::string pct;
    if (in_a && in_b && va != 0) pct = fmt::sprintf("%+.2f", 100.0 * (vb - va) / std::fabs(va));
    out << fmt::sprintf("%-48s %16.6g %16.6g %12.6g %9s\n", k.c_str(), va, vb, in_a && in_b ? vb - va : NAN, pct.c_str());
  }
  out << fmt::sprintf("%d values differ of %zu\n", differing, keys.size());
  return 0;
}

Subcommand add_diff(CLI::App& app) {
  auto d = std::make_shared<DiffArgs>();
  CLI::App* c = app.add_subcommand("diff", "Compare two JSON reports: every number that differs, with its change");
  c->add_option("a", d->a, "First report (the baseline)")->required();
  c->add_option("b", d->b, "Second report")->required();
  c->add_flag("--all", d->all, "Also list the values that are equal");
  c->add_option("--filter", d->filter, "Only values whose path contains this text, e.g. timing or error");
  return {c, [d] { return diff_command(*d, std::cout); }};
}

}  // namespace rg1::cli
