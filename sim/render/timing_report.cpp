#include "sim/render/timing_report.h"

#include <algorithm>
#include <cstdio>

#include "rtl_model/sc/timing_counters.h"
#include "traces/region_tables.h"
#include "sim/render/rtl_units.h"

namespace rg1::render {

namespace {
double pct(uint64_t part, uint64_t whole) { return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0; }
double ms(uint64_t ps) { return static_cast<double>(ps) * 1e-9; }

std::vector<double> frame_times_ms(const TimingResult& t) {
  std::vector<double> v;
  uint64_t prev = 0;
  for (const sc::FlipRecord& f : t.flips) {
    v.push_back(ms(f.flip_ps - prev));
    prev = f.flip_ps;
  }
  return v;
}
}  // namespace

std::string bottleneck(const TimingResult& t) {
  const sc::TimingSnapshot& e = t.end;
  std::string best = "memory";
  uint64_t best_v = e.mem_busy_cycles;
  for (int u = 0; u < sc::kUnitCount; ++u) {
    // A unit waiting on memory is not the bottleneck; memory is. Busy time alone ranks them.
    if (e.unit[u].busy > best_v) {
      best_v = e.unit[u].busy;
      best = sc::unit_name(u);
    }
  }
  return best;
}

void add_timing_json(nlohmann::json& rep, const TimingResult& t) {
  const sc::TimingSnapshot& e = t.end;
  rep["cycles"] = t.total_cycles;
  rep["total_cycles"] = t.total_cycles;
  rep["clock_hz"] = t.clock_hz;
  rep["chip_seconds"] = t.chip_seconds;
  rep["real_time_factor"] = t.real_time_factor;
  nlohmann::json units = nlohmann::json::object();
  for (int u = 0; u < sc::kUnitCount; ++u) {
    const sc::UnitTimes& x = e.unit[u];
    units[sc::unit_name(u)] = {{"busy", x.busy},         {"starved", x.starved},
                               {"blocked", x.blocked},   {"mem_wait", x.mem_wait},
                               {"busy_pct", pct(x.busy, e.cycles)}};
  }
  units["memory"] = {{"busy", e.mem_busy_cycles}, {"starved", e.cycles - std::min(e.cycles, e.mem_busy_cycles)},
                     {"blocked", 0}, {"busy_pct", pct(e.mem_busy_cycles, e.cycles)}, {"row_misses", e.row_misses}};
  rep["units"] = units;
  rep["bottleneck"] = bottleneck(t);
  nlohmann::json fifos = nlohmann::json::object();
  for (int f = 0; f < sc::kFifoCount; ++f)
    fifos[sc::fifo_name(f)] = {{"capacity", e.fifo[f].capacity}, {"max", e.fifo[f].max}, {"avg", e.fifo[f].average}};
  rep["fifos"] = fifos;
  nlohmann::json mem = nlohmann::json::object();
  for (int c = 0; c < sc::kClientCount; ++c) mem[sc::client_name(c)] = e.mem_bytes[c];
  rep["memory_bytes"] = mem;
  nlohmann::json flips = nlohmann::json::array();
  for (const sc::FlipRecord& f : t.flips)
    flips.push_back({{"frame", f.frame}, {"interval", f.interval}, {"ready_ms", ms(f.ready_ps)}, {"flip_ms", ms(f.flip_ps)},
                     {"vsync", f.vsync}, {"tear_line", f.tear_line}});
  rep["flips"] = flips;
  rep["frame_times_ms"] = frame_times_ms(t);
  rep["vsyncs"] = e.vsyncs;
  rep["vsync_waits"] = e.vsync_waits;
  rep["vsync_wait_cycles"] = e.vsync_wait_cycles;
  rep["tearing_flips"] = e.tearing_flips;
  rep["host"] = {{"fifo_stalls", e.fifo_stalls}, {"stall_cycles", e.host_stall_cycles},
                 {"bus_seconds", static_cast<double>(t.host_bus_ps) * 1e-12}};
  if (t.trace_events) rep["trace_events"] = t.trace_events;
  // Every registry counter at the end (rates since the reset), keyed by its CSV column name.
  nlohmann::json counters = nlohmann::json::object();
  const sc::TimingSnapshot zero;
  for (const sc::CounterInfo& c : sc::counter_registry())
    counters[c.name] = c.kind == sc::CounterKind::Rate ? nlohmann::json(c.rate(zero, e)) : nlohmann::json(c.value(e));
  rep["counters"] = counters;
  nlohmann::json frames = nlohmann::json::array(), regions = nlohmann::json::array();
  for (const traces::StretchStats& s : traces::frames_of(t.flip_snapshots)) frames.push_back(traces::to_json(s));
  for (const sc::RegionRecord& r : t.regions)
    if (r.done) regions.push_back(traces::to_json(traces::region_stats(r)));
  rep["per_frame"] = frames;
  rep["per_region"] = regions;
}

std::string stats_text(const TimingResult& t) {
  std::vector<traces::StretchStats> regions;
  for (const sc::RegionRecord& r : t.regions)
    if (r.done) regions.push_back(traces::region_stats(r));
  return traces::stats_text(traces::frames_of(t.flip_snapshots), regions);
}

void print_timing(std::ostream& out, const TimingResult& t) {
  const sc::TimingSnapshot& e = t.end;
  char line[512];
  std::snprintf(line, sizeof line, "  cycles     %llu (%.4f ms at %.0f MHz); real-time factor %.3f (chip time / wall time of the run)\n",
                static_cast<unsigned long long>(t.total_cycles), t.chip_seconds * 1e3, t.clock_hz * 1e-6,
                t.real_time_factor);
  out << line;
  std::string busy = "  busy       ";
  for (int u = 0; u < sc::kUnitCount; ++u) {
    std::snprintf(line, sizeof line, "%s %.1f%%, ", sc::unit_name(u), pct(e.unit[u].busy, e.cycles));
    busy += line;
  }
  std::snprintf(line, sizeof line, "memory %.1f%% (bottleneck: %s)\n", pct(e.mem_busy_cycles, e.cycles), bottleneck(t).c_str());
  out << busy << line;
  const sc::FlipSummary& fs = t.flip_summary;  // the whole run's, whatever was kept
  if (fs.count > 0) {
    std::snprintf(line, sizeof line, "  frames     %u flips, frame time %.3f..%.3f ms; %u vsync waits, %u tearing flips\n",
                  fs.count, ms(fs.shortest_ps), ms(fs.longest_ps), e.vsync_waits, e.tearing_flips);
    out << line;
  }
  std::snprintf(line, sizeof line, "  host bus   %.4f ms busy, %u FIFO-full stalls (%llu cycles)\n",
                static_cast<double>(t.host_bus_ps) * 1e-9, e.fifo_stalls,
                static_cast<unsigned long long>(e.host_stall_cycles));
  out << line;
}

namespace {
RtlComparison::Row row(const std::string& name, uint64_t rtl, uint64_t approx) {
  const double err = rtl ? 100.0 * (static_cast<double>(approx) - static_cast<double>(rtl)) / static_cast<double>(rtl) : 0.0;
  return {name, rtl, approx, err};
}
double per_second(uint64_t cycles, double wall) { return wall > 0 ? static_cast<double>(cycles) / wall : 0.0; }
}  // namespace

RtlComparison compare_rtl(const RenderResult& r) {
  RtlComparison c;
  if (!r.timing || !r.approx_reference) return c;
  const TimingResult& t = *r.timing;
  const TimingResult& a = *r.approx_reference;
  for (const std::string& name : r.rtl_units) {
    if (const RtlUnitInfo* u = find_rtl_unit(name)) {
      if (u->beside) {
        c.units.push_back(row(name, t.fog_busy_cycles, a.fog_busy_cycles));
      } else if (u->resolve) {
        c.units.push_back(row(name, t.resolve_busy_cycles, a.resolve_busy_cycles));
      } else {
        c.units.push_back(row(name, t.end.unit[u->unit].busy, a.end.unit[u->unit].busy));
      }
    } else if (find_rtl_memory(name)) {
      // The controller's busy cycles against the cost model's charge for the same requests in
      // the same run (scanout's share depends on the run's length, so not the approx run's).
      c.units.push_back(row(name, t.end.mem_busy_cycles, t.end.mem_busy_estimate_cycles));
    }
  }
  c.total = row("frame", t.total_cycles, a.total_cycles);
  c.rtl_wall_seconds = t.wall_seconds;
  c.approx_wall_seconds = a.wall_seconds;
  c.rtl_cpu_seconds = t.cpu_seconds;
  c.approx_cpu_seconds = a.cpu_seconds;
  c.rtl_cycles_per_second = per_second(t.total_cycles, t.wall_seconds);
  c.approx_cycles_per_second = per_second(a.total_cycles, a.wall_seconds);
  return c;
}

nlohmann::json to_json(const RtlComparison& c) {
  nlohmann::json units = nlohmann::json::object();
  nlohmann::json names = nlohmann::json::array();
  for (const RtlComparison::Row& u : c.units) {
    names.push_back(u.unit);
    units[u.unit] = {{"rtl_busy_cycles", u.rtl}, {"approx_busy_cycles", u.approx}, {"error_pct", u.error_pct}};
  }
  return {{"rtl_units", names},
          {"units", units},
          {"total_cycles", {{"rtl", c.total.rtl}, {"approx", c.total.approx}, {"error_pct", c.total.error_pct}}},
          {"wall_seconds", {{"rtl", c.rtl_wall_seconds}, {"approx", c.approx_wall_seconds}}},
          {"cycles_per_second", {{"rtl", c.rtl_cycles_per_second}, {"approx", c.approx_cycles_per_second}}}};
}

void print_rtl_comparison(std::ostream& out, const RtlComparison& c) {
  char line[256];
  std::snprintf(line, sizeof line, "  rtl/approx %-12s %14s %14s %9s\n", "unit", "rtl busy", "approx busy", "error");
  out << line;
  for (const RtlComparison::Row& u : c.units) {
    std::snprintf(line, sizeof line, "             %-12s %14llu %14llu %+8.2f%%\n", u.unit.c_str(),
                  static_cast<unsigned long long>(u.rtl), static_cast<unsigned long long>(u.approx), u.error_pct);
    out << line;
  }
  std::snprintf(line, sizeof line, "             %-12s %14llu %14llu %+8.2f%%  (total cycles)\n", c.total.unit.c_str(),
                static_cast<unsigned long long>(c.total.rtl), static_cast<unsigned long long>(c.total.approx),
                c.total.error_pct);
  out << line;
  const double speedup = c.approx_wall_seconds > 0 ? c.rtl_wall_seconds / c.approx_wall_seconds : 0.0;
  std::snprintf(line, sizeof line,
                "             wall %.4f s rtl, %.4f s approx (approx %.1fx faster); %.3f M vs %.3f M cycles/s\n",
                c.rtl_wall_seconds, c.approx_wall_seconds, speedup, c.rtl_cycles_per_second * 1e-6,
                c.approx_cycles_per_second * 1e-6);
  out << line;
  const double cpu_ratio = c.approx_cpu_seconds > 0 ? c.rtl_cpu_seconds / c.approx_cpu_seconds : 0.0;
  std::snprintf(line, sizeof line, "             cpu  %.4f s rtl, %.4f s approx (approx %.1fx less CPU)\n",
                c.rtl_cpu_seconds, c.approx_cpu_seconds, cpu_ratio);
  out << line;
}

}  // namespace rg1::render
