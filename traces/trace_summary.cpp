#include "traces/trace_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

namespace rg1::traces {

namespace {

uint64_t u64(const nlohmann::json& j, const char* k) { return j.contains(k) ? j.at(k).get<uint64_t>() : 0; }
double num(const nlohmann::json& j, const char* k) { return j.contains(k) ? j.at(k).get<double>() : 0.0; }

// A stretch in the shape traces/region_tables.cpp writes it.
SummaryRow row_of(const nlohmann::json& j) {
  SummaryRow r;
  r.label = j.at("label");
  r.kind = j.at("kind");
  r.frame = j.value("frame", 0u);
  r.begin_ms = num(j, "begin_ms");
  r.end_ms = num(j, "end_ms");
  r.cycles = u64(j, "cycles");
  r.limiter = j.value("limiter", "");
  r.next = j.value("next", "");
  r.limiter_pct = num(j, "limiter_pct");
  r.next_pct = num(j, "next_pct");
  r.margin_pct = num(j, "margin_pct");
  r.vsync_wait_cycles = u64(j, "vsync_wait_cycles");
  if (j.contains("work")) {
    r.triangles = u64(j["work"], "triangles_in");
    r.samples = u64(j["work"], "samples_rasterized");
  }
  if (j.contains("memory"))
    for (const auto& [client, m] : j["memory"].items()) r.bytes += u64(m, "bytes");
  r.has_stats = true;
  return r;
}

void add_region_busy(Summary& s, const nlohmann::json& j) {
  if (!j.contains("units")) return;
  for (const auto& [unit, t] : j["units"].items()) {
    auto it = std::find_if(s.region_busy.begin(), s.region_busy.end(), [&](const auto& p) { return p.first == unit; });
    if (it == s.region_busy.end()) it = s.region_busy.insert(s.region_busy.end(), {unit, 0});
    it->second += u64(t, "busy");
  }
}

}  // namespace

Summary summarize(const nlohmann::json& doc) {
  Summary s;
  if (doc.contains("per_region")) {  // a report
    for (const nlohmann::json& f : doc["per_frame"]) s.frames.push_back(row_of(f));
    for (const nlohmann::json& r : doc["per_region"]) {
      s.regions.push_back(row_of(r));
      add_region_busy(s, r);
    }
    if (doc.contains("memory_bytes"))
      for (const auto& [client, b] : doc["memory_bytes"].items()) s.bytes.emplace_back(client, b.get<uint64_t>());
    s.seconds = num(doc, "chip_seconds");
    s.vsync_waits = u64(doc, "vsync_waits");
    s.vsync_wait_cycles = u64(doc, "vsync_wait_cycles");
    return s;
  }
  if (!doc.contains("traceEvents")) throw std::runtime_error("neither an rg1 report (per_region) nor a Chrome trace (traceEvents)");
  std::map<std::string, uint64_t> bytes;
  double end_us = 0;
  for (const nlohmann::json& e : doc["traceEvents"]) {
    if (e.value("ph", "") == "C") end_us = std::max(end_us, e.value("ts", 0.0));
    if (e.value("ph", "") != "X") continue;
    const std::string cat = e.value("cat", "");
    end_us = std::max(end_us, e.value("ts", 0.0) + e.value("dur", 0.0));
    if (cat == "frame") {
      SummaryRow r;
      r.label = e.at("name");
      r.kind = "frame";
      r.begin_ms = e.value("ts", 0.0) * 1e-3;
      r.end_ms = r.begin_ms + e.value("dur", 0.0) * 1e-3;
      s.frames.push_back(r);
    } else if (cat == "swap" && e.value("name", "") == "vsync wait") {
      ++s.vsync_waits;
    } else if (e.contains("args") && e["args"].contains("label")) {
      const nlohmann::json& a = e["args"];
      s.regions.push_back(row_of(a));
      add_region_busy(s, a);
      if (a.contains("memory"))
        for (const auto& [client, m] : a["memory"].items()) bytes[client] += u64(m, "bytes");
    }
  }
  for (const auto& [c, b] : bytes) s.bytes.emplace_back(c, b);
  // Slices arrive as they end; the table is in the order they began.
  std::stable_sort(s.regions.begin(), s.regions.end(), [](const SummaryRow& a, const SummaryRow& b) { return a.begin_ms < b.begin_ms; });
  s.seconds = end_us * 1e-6;
  return s;
}

std::string summary_text(const Summary& s) {
  std::string o;
  char b[320];
  o += "frames\n";
  std::snprintf(b, sizeof b, "  %-10s %10s %10s %10s  %-18s %-18s %8s %12s\n", "frame", "begin ms", "ms", "cycles",
                "limiter", "next", "margin", "vsync wait");
  o += b;
  for (const SummaryRow& r : s.frames) {
    if (r.has_stats) {
      std::snprintf(b, sizeof b, "  %-10s %10.3f %10.3f %10llu  %-8s %7.1f%%  %-8s %7.1f%% %7.1f%% %12llu\n", r.label.c_str(),
                    r.begin_ms, r.end_ms - r.begin_ms, static_cast<unsigned long long>(r.cycles), r.limiter.c_str(),
                    r.limiter_pct, r.next.c_str(), r.next_pct, r.margin_pct, static_cast<unsigned long long>(r.vsync_wait_cycles));
    } else {
      std::snprintf(b, sizeof b, "  %-10s %10.3f %10.3f %10s  (a trace's frame slices carry no counters: summarize the report)\n",
                    r.label.c_str(), r.begin_ms, r.end_ms - r.begin_ms, "");
    }
    o += b;
  }
  o += "regions (draws, clears, resolves, swaps)\n";
  std::snprintf(b, sizeof b, "  %-12s %5s %10s %10s  %-18s %-18s %8s %9s %9s %10s\n", "region", "frame", "begin ms", "cycles",
                "limiter", "next", "margin", "triangles", "samples", "bytes");
  o += b;
  for (const SummaryRow& r : s.regions) {
    std::snprintf(b, sizeof b, "  %-12s %5u %10.3f %10llu  %-8s %7.1f%%  %-8s %7.1f%% %7.1f%% %9llu %9llu %10llu\n",
                  r.label.c_str(), r.frame, r.begin_ms, static_cast<unsigned long long>(r.cycles), r.limiter.c_str(),
                  r.limiter_pct, r.next.c_str(), r.next_pct, r.margin_pct, static_cast<unsigned long long>(r.triangles),
                  static_cast<unsigned long long>(r.samples), static_cast<unsigned long long>(r.bytes));
    o += b;
  }
  std::snprintf(b, sizeof b, "vsync waits: %llu (%llu cycles)\n", static_cast<unsigned long long>(s.vsync_waits),
                static_cast<unsigned long long>(s.vsync_wait_cycles));
  o += b;
  o += "bandwidth per client over the run\n";
  for (const auto& [c, by] : s.bytes) {
    std::snprintf(b, sizeof b, "  %-12s %12llu bytes %10.1f MB/s\n", c.c_str(), static_cast<unsigned long long>(by),
                  s.seconds > 0 ? static_cast<double>(by) / s.seconds * 1e-6 : 0.0);
    o += b;
  }
  return o;
}

nlohmann::json summary_json(const Summary& s) {
  auto rows = [](const std::vector<SummaryRow>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const SummaryRow& r : v)
      a.push_back({{"label", r.label}, {"kind", r.kind}, {"frame", r.frame}, {"cycles", r.cycles}, {"limiter", r.limiter},
                   {"limiter_pct", r.limiter_pct}, {"next", r.next}, {"margin_pct", r.margin_pct},
                   {"triangles", r.triangles}, {"samples", r.samples}, {"bytes", r.bytes}});
    return a;
  };
  nlohmann::json bytes = nlohmann::json::object(), busy = nlohmann::json::object();
  for (const auto& [c, b] : s.bytes) bytes[c] = b;
  for (const auto& [u, b] : s.region_busy) busy[u] = b;
  return {{"frames", rows(s.frames)}, {"regions", rows(s.regions)}, {"bytes", bytes}, {"region_busy", busy},
          {"seconds", s.seconds}, {"vsync_waits", s.vsync_waits}};
}

std::string diff_text(const nlohmann::json& a, const nlohmann::json& b) {
  for (const nlohmann::json* j : {&a, &b})
    if (!j->contains("units") || !j->contains("per_frame"))
      throw std::runtime_error("rg1 trace diff needs two rg1 reports of a timed run (rg1 render --report)");
  auto mean_frame_ms = [](const nlohmann::json& r) {
    const nlohmann::json& f = r["per_frame"];
    double sum = 0;
    for (const nlohmann::json& x : f) sum += num(x, "end_ms") - num(x, "begin_ms");
    return f.empty() ? 0.0 : sum / static_cast<double>(f.size());
  };
  auto frames = [](const nlohmann::json& r) { return std::max<size_t>(1, r["per_frame"].size()); };
  const double fa = mean_frame_ms(a), fb = mean_frame_ms(b);
  std::string o;
  char line[320];
  std::snprintf(line, sizeof line, "mean frame time %.3f ms -> %.3f ms (%+.3f ms, %+.1f%%); bottleneck %s -> %s\n", fa, fb, fb - fa,
                fa > 0 ? 100.0 * (fb - fa) / fa : 0.0, a.value("bottleneck", "?").c_str(), b.value("bottleneck", "?").c_str());
  o += line;
  struct Change {
    std::string unit;
    double d[4], own;
  };
  std::vector<Change> ch;
  static const char* const kStates[] = {"busy", "starved", "blocked", "mem_wait"};
  const double na = static_cast<double>(frames(a)), nb = static_cast<double>(frames(b));
  for (const auto& [unit, ua] : a["units"].items()) {
    if (!b["units"].contains(unit)) continue;
    const nlohmann::json& ub = b["units"][unit];
    Change c{unit, {}, 0};
    for (int k = 0; k < 4; ++k) c.d[k] = static_cast<double>(u64(ub, kStates[k])) / nb - static_cast<double>(u64(ua, kStates[k])) / na;
    c.own = c.d[0];
    ch.push_back(c);
  }
  std::stable_sort(ch.begin(), ch.end(), [](const Change& x, const Change& y) { return std::fabs(x.own) > std::fabs(y.own); });
  std::snprintf(line, sizeof line, "%-8s %14s %14s %14s %14s   (change in cycles per frame)\n", "unit", "busy", "starved", "blocked",
                "mem_wait");
  o += line;
  for (const Change& c : ch) {
    std::snprintf(line, sizeof line, "%-8s %+14.0f %+14.0f %+14.0f %+14.0f\n", c.unit.c_str(), c.d[0], c.d[1], c.d[2], c.d[3]);
    o += line;
  }
  return o;
}

}  // namespace rg1::traces
