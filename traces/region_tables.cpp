#include "traces/region_tables.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>

namespace rg1::traces {

namespace {

double pct(uint64_t part, uint64_t whole) { return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0; }

// The command processor's work counters worth a column (the timing ones have their own).
bool is_work_counter(uint32_t i) {
  return i < static_cast<uint32_t>(regs::Counter::CYCLES) || i == static_cast<uint32_t>(regs::Counter::SWAPS);
}

void finish(StretchStats& s) {
  uint64_t busy[sc::kUnitCount];
  for (int u = 0; u < sc::kUnitCount; ++u) busy[u] = s.unit[u].busy;
  s.limiter = limiter_of(busy, s.mem_busy_cycles, s.cycles);
}

}  // namespace

Limiter limiter_of(const uint64_t (&busy)[sc::kUnitCount], uint64_t mem_busy, uint64_t span) {
  std::vector<std::pair<uint64_t, std::string>> load;
  for (int u = 0; u < sc::kUnitCount; ++u) load.emplace_back(busy[u], sc::unit_name(u));
  load.emplace_back(mem_busy, "memory");
  // Most work first; ties by name, so the answer is deterministic.
  std::sort(load.begin(), load.end(), [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
  Limiter l;
  l.unit = load[0].first > 0 ? load[0].second : kNoUnit;
  l.next = load[1].first > 0 ? load[1].second : kNoUnit;
  l.pct = pct(load[0].first, span);
  l.next_pct = pct(load[1].first, span);
  l.margin_pct = l.pct - l.next_pct;
  return l;
}

StretchStats region_stats(const sc::RegionRecord& r) {
  StretchStats s;
  s.label = r.label();
  s.kind = sc::region_kind_name(r.kind);
  s.frame = r.frame;
  s.begin_ps = r.begin_ps;
  s.end_ps = r.end_ps;
  s.cycles = r.cycles;
  std::copy(std::begin(r.unit), std::end(r.unit), std::begin(s.unit));
  s.mem_busy_cycles = r.mem_busy_cycles;
  std::copy(std::begin(r.mem_bytes), std::end(r.mem_bytes), std::begin(s.mem_bytes));
  std::copy(std::begin(r.mem_row_misses), std::end(r.mem_row_misses), std::begin(s.mem_row_misses));
  s.work = r.work;
  finish(s);
  return s;
}

StretchStats frame_stats(uint32_t frame, const sc::TimingSnapshot& a, const sc::TimingSnapshot& b) {
  StretchStats s;
  s.label = "frame " + std::to_string(frame);
  s.kind = "frame";
  s.frame = frame;
  s.begin_ps = a.time_ps;
  s.end_ps = b.time_ps;
  s.cycles = b.cycles - a.cycles;
  for (int u = 0; u < sc::kUnitCount; ++u) {
    s.unit[u].busy = b.unit[u].busy - a.unit[u].busy;
    s.unit[u].starved = b.unit[u].starved - a.unit[u].starved;
    s.unit[u].blocked = b.unit[u].blocked - a.unit[u].blocked;
    s.unit[u].mem_wait = b.unit[u].mem_wait - a.unit[u].mem_wait;
  }
  s.mem_busy_cycles = b.mem_busy_cycles - a.mem_busy_cycles;
  for (int c = 0; c < sc::kClientCount; ++c) {
    s.mem_bytes[c] = b.mem_bytes[c] - a.mem_bytes[c];
    s.mem_row_misses[c] = b.mem_row_misses[c] - a.mem_row_misses[c];
  }
  for (uint32_t i = 0; i < regs::COUNTER_COUNT; ++i) s.work[i] = b.work[i] - a.work[i];
  s.vsync_waits = b.vsync_waits - a.vsync_waits;
  s.vsync_wait_cycles = b.vsync_wait_cycles - a.vsync_wait_cycles;
  finish(s);
  return s;
}

std::vector<StretchStats> frames_of(const std::vector<sc::TimingSnapshot>& at_flips) {
  std::vector<StretchStats> v;
  sc::TimingSnapshot prev;  // the counter reset: everything 0
  for (size_t i = 0; i < at_flips.size(); ++i) {
    // A counter reset between two flips starts the frame over at the reset.
    const sc::TimingSnapshot& from = at_flips[i].cycles >= prev.cycles ? prev : sc::TimingSnapshot{};
    v.push_back(frame_stats(static_cast<uint32_t>(i), from, at_flips[i]));
    prev = at_flips[i];
  }
  return v;
}

nlohmann::json to_json(const StretchStats& s) {
  nlohmann::json units = nlohmann::json::object();
  for (int u = 0; u < sc::kUnitCount; ++u) {
    const sc::UnitTimes& x = s.unit[u];
    units[sc::unit_name(u)] = {{"busy", x.busy}, {"starved", x.starved}, {"blocked", x.blocked}, {"mem_wait", x.mem_wait}};
  }
  nlohmann::json mem = nlohmann::json::object();
  for (int c = 0; c < sc::kClientCount; ++c)
    mem[sc::client_name(c)] = {{"bytes", s.mem_bytes[c]}, {"row_misses", s.mem_row_misses[c]}};
  nlohmann::json work = nlohmann::json::object();
  for (uint32_t i = 0; i < regs::COUNTER_COUNT; ++i)
    if (is_work_counter(i)) work[regs::counter_name(static_cast<regs::Counter>(i))] = s.work[i];
  nlohmann::json j = {{"label", s.label},
                      {"kind", s.kind},
                      {"frame", s.frame},
                      {"begin_ms", static_cast<double>(s.begin_ps) * 1e-9},
                      {"end_ms", static_cast<double>(s.end_ps) * 1e-9},
                      {"cycles", s.cycles},
                      {"units", units},
                      {"memory_busy", s.mem_busy_cycles},
                      {"memory", mem},
                      {"work", work},
                      {"limiter", s.limiter.unit},
                      {"limiter_pct", s.limiter.pct},
                      {"next", s.limiter.next},
                      {"next_pct", s.limiter.next_pct},
                      {"margin_pct", s.limiter.margin_pct}};
  if (s.kind == "frame") {
    j["vsync_waits"] = s.vsync_waits;
    j["vsync_wait_cycles"] = s.vsync_wait_cycles;
  }
  return j;
}

namespace {
void stat(std::string& o, const std::string& name, uint64_t v, const std::string& doc) {
  char b[256];
  std::snprintf(b, sizeof b, "%-52s %20" PRIu64 "  # %s\n", name.c_str(), v, doc.c_str());
  o += b;
}
void stat_f(std::string& o, const std::string& name, double v, const std::string& doc) {
  char b[256];
  std::snprintf(b, sizeof b, "%-52s %20.2f  # %s\n", name.c_str(), v, doc.c_str());
  o += b;
}
void block(std::string& o, const StretchStats& s) {
  std::string p = s.label;
  for (char& c : p)
    if (c == ' ') c = '.';
  o += "\n---------- " + s.label + " ----------\n";
  stat(o, p + ".frame", s.frame, "frame it belongs to");
  stat(o, p + ".begin_ps", s.begin_ps, "start (simulated ps)");
  stat(o, p + ".cycles", s.cycles, "core cycles it spans");
  for (int u = 0; u < sc::kUnitCount; ++u) {
    const std::string n = p + "." + sc::unit_name(u);
    stat(o, n + ".busy_cycles", s.unit[u].busy, "working");
    stat(o, n + ".starved_cycles", s.unit[u].starved, "not working on it (starved, or on another region)");
    stat(o, n + ".blocked_cycles", s.unit[u].blocked, "held by a full output FIFO (CP: drain, flip)");
    stat(o, n + ".mem_wait_cycles", s.unit[u].mem_wait, "waiting for its memory traffic");
  }
  stat(o, p + ".memory.busy_cycles", s.mem_busy_cycles, "SDRAM cycles of its traffic");
  for (int c = 0; c < sc::kClientCount; ++c) {
    const std::string n = p + ".memory." + sc::client_name(c);
    stat(o, n + ".bytes", s.mem_bytes[c], "bytes moved");
    stat(o, n + ".row_misses", s.mem_row_misses[c], "rows opened");
  }
  for (uint32_t i = 0; i < regs::COUNTER_COUNT; ++i)
    if (is_work_counter(i)) stat(o, p + ".work." + regs::counter_name(static_cast<regs::Counter>(i)), s.work[i], "work counter");
  o += p + ".limiter" + std::string(52 - std::min<size_t>(52, p.size() + 8), ' ') + " " + s.limiter.unit + "  # unit with the most own work\n";
  stat_f(o, p + ".limiter_pct", s.limiter.pct, "its work, % of the cycles");
  o += p + ".next" + std::string(52 - std::min<size_t>(52, p.size() + 5), ' ') + " " + s.limiter.next + "  # the unit after it\n";
  stat_f(o, p + ".margin_pct", s.limiter.margin_pct, "percentage points between the two");
}
}  // namespace

std::string stats_text(const std::vector<StretchStats>& frames, const std::vector<StretchStats>& regions) {
  std::string o = "---------- Begin Simulation Statistics ----------\n";
  for (const StretchStats& s : frames) block(o, s);
  for (const StretchStats& s : regions) block(o, s);
  o += "\n---------- End Simulation Statistics   ----------\n";
  return o;
}

}  // namespace rg1::traces
