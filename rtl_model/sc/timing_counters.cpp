#include "rtl_model/sc/timing_counters.h"

#include <cctype>
#include <cmath>

#include "rg1/regs.h"

namespace rg1::sc {

namespace {

using Get = std::function<uint64_t(const TimingSnapshot&)>;

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// Long names for the doc lines, by unit and by FIFO.
const char* unit_doc(int u) {
  static const char* const d[kUnitCount] = {
      "the command processor (decoding FIFO entries, feeding the pipeline)",
      "T&L (index fetch, vertex cache, transform and lighting)",
      "setup (clip test, clipping, snap, edges, culling, plane equations)",
      "the interpolator (span walking, attribute iteration)",
      "the Z unit (depth read, compare, write; depth clears)",
      "colour write (fog blend, dither, write; colour clears, AA resolve)"};
  return d[u];
}
const char* fifo_doc(int f) {
  static const char* const d[kFifoCount] = {"the command FIFO (host to command processor, command words)",
                                            "the FIFO into T&L (work batches)",
                                            "the FIFO into setup (work batches)",
                                            "the FIFO into the interpolator (work batches)",
                                            "the FIFO into the Z unit (work batches)",
                                            "the FIFO into colour write (work batches)"};
  return d[f];
}
const char* client_doc(int c) {
  static const char* const d[kClientCount] = {"depth reads of the Z unit",
                                              "depth writes of the Z unit, clears included",
                                              "colour writes, clears and the AA resolve's output included",
                                              "sample reads of the AA resolve",
                                              "index and vertex fetches of T&L",
                                              "front-buffer reads of scanout",
                                              "host writes through the memory aperture and host readback"};
  return d[c];
}

uint64_t state_of(const UnitTimes& u, int k) {
  switch (k) {
    case 0: return u.busy;
    case 1: return u.starved;
    case 2: return u.blocked;
    default: return u.mem_wait;
  }
}

std::vector<CounterInfo> build() {
  std::vector<CounterInfo> r;
  auto cum = [&r](std::string name, std::string unit, std::string doc, std::string reg, Get v) {
    r.push_back({std::move(name), std::move(unit), CounterKind::Cumulative, std::move(doc), std::move(reg), "", "",
                 std::move(v), {}, 1.0, 1.0});
  };
  auto level = [&r](std::string name, std::string doc, std::string reg, std::string track, std::string key, Get v) {
    r.push_back({std::move(name), "entries", CounterKind::Level, std::move(doc), std::move(reg), std::move(track),
                 std::move(key), std::move(v), {}, 1.0, 1.0});
  };
  auto rate = [&r](std::string name, std::string unit, std::string doc, std::string reg, std::string track,
                   std::string key, Get num, Get den, double scale, double reg_scale) {
    r.push_back({std::move(name), std::move(unit), CounterKind::Rate, std::move(doc), std::move(reg), std::move(track),
                 std::move(key), std::move(num), std::move(den), scale, reg_scale});
  };
  const Get elapsed = [](const TimingSnapshot& s) { return s.elapsed_ps; };

  cum("time_ps", "ps", "Simulated time (absolute, not reset).", "", [](const TimingSnapshot& s) { return s.time_ps; });
  cum("cycles", "cycles", "Core clock cycles since the counters were reset.", "CYCLES",
      [](const TimingSnapshot& s) { return s.cycles; });
  static const char* const kState[] = {"busy", "starved", "blocked", "mem_wait"};
  static const char* const kStateReg[] = {"BUSY", "STARVED", "BLOCKED", "MEMWAIT"};
  static const char* const kStateDoc[] = {
      "spent working", "waited for input",
      "was held by the unit after it (a full output FIFO; for the command processor also a drain or a flip)",
      "waited for its own memory traffic after its work for a batch was done"};
  for (int u = 0; u < kUnitCount; ++u) {
    const std::string n = unit_name(u);
    for (int k = 0; k < 4; ++k)
      cum(n + "_" + kState[k], "cycles", std::string("Cycles ") + unit_doc(u) + " " + kStateDoc[k] + ".",
          upper(n) + "_" + kStateReg[k] + "_CYCLES", [u, k](const TimingSnapshot& s) { return state_of(s.unit[u], k); });
  }
  for (int u = 0; u < kUnitCount; ++u) {
    const std::string n = unit_name(u);
    const Get all = [u](const TimingSnapshot& s) {
      return s.unit[u].busy + s.unit[u].starved + s.unit[u].blocked + s.unit[u].mem_wait;
    };
    // Shares of the unit's own accounted time, so the four add up to 100 in every interval.
    for (int k = 0; k < 4; ++k)
      rate(n + "_" + kState[k] + "_pct", "%", std::string("Share of the interval ") + unit_doc(u) + " " + kStateDoc[k] + ".",
           "", n, kState[k], [u, k](const TimingSnapshot& s) { return state_of(s.unit[u], k); }, all, 100.0, 1.0);
  }
  for (int f = 0; f < kFifoCount; ++f) {
    const std::string n = std::string("fifo_") + fifo_name(f), track = std::string("fifo ") + fifo_name(f);
    level(n + "_level", std::string("Occupancy of ") + fifo_doc(f) + " at the moment.", "", "", "",
          [f](const TimingSnapshot& s) { return uint64_t{s.fifo[f].level}; });
    level(n + "_max", std::string("Highest occupancy of ") + fifo_doc(f) + " since the reset.",
          "FIFO_" + upper(fifo_name(f)) + "_MAX", track + " high-water", "max",
          [f](const TimingSnapshot& s) { return uint64_t{s.fifo[f].max}; });
    level(n + "_interval_max", std::string("Highest occupancy of ") + fifo_doc(f) + " within the sampling interval.", "",
          track, "max", [f](const TimingSnapshot& s) { return uint64_t{s.fifo[f].window_max}; });
    rate(n + "_avg", "entries",
         std::string("Time-averaged occupancy of ") + fifo_doc(f) + " (register: since the reset, in 1/256 entries).",
         "FIFO_" + upper(fifo_name(f)) + "_AVG", track, "avg", [f](const TimingSnapshot& s) { return s.fifo[f].area_ps; },
         elapsed, 1.0, 256.0);
  }
  cum("mem_busy", "cycles", "Cycles the SDRAM was transferring data or opening rows.", "MEM_BUSY_CYCLES",
      [](const TimingSnapshot& s) { return s.mem_busy_cycles; });
  rate("mem_busy_pct", "%", "Share of the interval the SDRAM was busy.", "", "memory", "busy",
       [](const TimingSnapshot& s) { return s.mem_busy_cycles; }, [](const TimingSnapshot& s) { return s.cycles; }, 100.0,
       1.0);
  cum("row_misses", "rows", "Accesses that had to close one 2 KiB row and open another.", "MEM_ROW_MISSES",
      [](const TimingSnapshot& s) { return s.row_misses; });
  for (int c = 0; c < kClientCount; ++c) {
    const std::string n = client_name(c);
    cum("bytes_" + n, "bytes", std::string("Bytes moved for ") + client_doc(c) + ", counted as they are transferred.",
        "MEM_BYTES_" + upper(n), [c](const TimingSnapshot& s) { return s.mem_bytes[c]; });
  }
  for (int c = 0; c < kClientCount; ++c) {
    const std::string n = client_name(c);
    cum("row_misses_" + n, "rows", std::string("Rows opened for ") + client_doc(c) + ".", "",
        [c](const TimingSnapshot& s) { return s.mem_row_misses[c]; });
  }
  for (int c = 0; c < kClientCount; ++c) {
    const std::string n = client_name(c);
    // bytes per ps x 1e6 = MB/s; never above bus_bytes x core clock (test Counters.*BandwidthBelowPeak).
    rate("bandwidth_" + n, "MB/s", std::string("Bandwidth of ") + client_doc(c) + ".", "", "bandwidth MB/s", n,
         [c](const TimingSnapshot& s) { return s.mem_bytes[c]; }, elapsed, 1e6, 1.0);
  }
  cum("vsyncs", "vblanks", "Vertical blanks since the reset.", "", [](const TimingSnapshot& s) { return uint64_t{s.vsyncs}; });
  cum("frames", "flips",
      "Flips performed, counted when the displayed buffer changes (at the vertical blank a SWAP waited for).", "FRAMES",
      [](const TimingSnapshot& s) { return uint64_t{s.frames}; });
  cum("swaps", "commands", "SWAP commands the command processor executed (their flips may still wait).", "SWAPS",
      [](const TimingSnapshot& s) { return uint64_t{s.swaps}; });
  cum("vsync_waits", "flips", "SWAPs that waited for a vertical blank before flipping.", "VSYNC_WAITS",
      [](const TimingSnapshot& s) { return uint64_t{s.vsync_waits}; });
  cum("vsync_wait_cycles", "cycles", "Cycles from a SWAP's work being done to its flip.", "VSYNC_WAIT_CYCLES",
      [](const TimingSnapshot& s) { return s.vsync_wait_cycles; });
  cum("tearing_flips", "flips", "Interval-0 SWAPs that flipped while scanout was inside the visible lines.",
      "TEARING_FLIPS", [](const TimingSnapshot& s) { return uint64_t{s.tearing_flips}; });
  cum("fifo_stalls", "writes", "Host writes that found the command FIFO full.", "",
      [](const TimingSnapshot& s) { return uint64_t{s.fifo_stalls}; });
  cum("host_stall_cycles", "cycles", "Cycles host writes spent stalled on a full command FIFO.", "HOST_STALL_CYCLES",
      [](const TimingSnapshot& s) { return s.host_stall_cycles; });
  return r;
}

// Register index -> registry entry, or null for a register the registry does not hold.
const std::vector<const CounterInfo*>& by_register() {
  static const std::vector<const CounterInfo*> t = [] {
    std::vector<const CounterInfo*> v(regs::COUNTER_COUNT, nullptr);
    // Each register's name upper-cased once (not once per registry entry: the first counter read
    // of a process, often inside a run, builds this table).
    std::vector<std::string> names(regs::COUNTER_COUNT);
    for (uint32_t i = 0; i < regs::COUNTER_COUNT; ++i) names[i] = upper(regs::counter_name(static_cast<regs::Counter>(i)));
    for (const CounterInfo& c : counter_registry()) {
      if (c.reg.empty()) continue;
      for (uint32_t i = 0; i < regs::COUNTER_COUNT; ++i)
        if (names[i] == c.reg) v[i] = &c;
    }
    return v;
  }();
  return t;
}

}  // namespace

const char* kind_name(CounterKind k) {
  switch (k) {
    case CounterKind::Cumulative: return "cumulative";
    case CounterKind::Level: return "level";
    case CounterKind::Rate: return "rate";
  }
  return "?";
}

double CounterInfo::rate(const TimingSnapshot& a, const TimingSnapshot& b) const {
  const uint64_t na = value(a), nb = value(b), da = per(a), db = per(b);
  if (db <= da || nb < na) return 0.0;
  return scale * static_cast<double>(nb - na) / static_cast<double>(db - da);
}

const std::vector<CounterInfo>& counter_registry() {
  static const std::vector<CounterInfo> r = build();
  return r;
}

bool timing_counter(const TimingSnapshot& s, uint32_t i, uint32_t& v) {
  if (i >= regs::COUNTER_COUNT) return false;
  const CounterInfo* c = by_register()[i];
  if (!c) return false;
  if (c->kind == CounterKind::Rate)
    v = static_cast<uint32_t>(std::llround(c->rate(TimingSnapshot{}, s) * c->reg_scale));
  else
    v = static_cast<uint32_t>(c->value(s));  // 32 bits, wrapping
  return true;
}

std::string counter_docs_table() {
  std::string t = "| name | unit | kind | register | trace track | counts |\n|---|---|---|---|---|---|\n";
  for (const CounterInfo& c : counter_registry()) {
    const std::string reg = c.reg.empty() ? "" : "CNT_" + c.reg;
    const std::string track = c.track.empty() ? "" : "`" + c.track + "`." + c.key;
    t += "| `" + c.name + "` | " + c.unit + " | " + kind_name(c.kind) + " | " + reg + " | " + track + " | " + c.doc + " |\n";
  }
  return t;
}

}  // namespace rg1::sc
