#include "traces/chrome_trace.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rg1::traces {

namespace {
enum Track : int { kFrames = 1, kDraws = 2, kSwaps = 3 };
constexpr int kPid = 1;

// Chrome's trace format counts time in microseconds; six decimals keep picoseconds.
std::string us(uint64_t ps) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6f", static_cast<double>(ps) * 1e-6);
  return b;
}
// `scaled` / 10^decimals, printed exactly.
void append_fixed(std::string& out, uint64_t scaled, int decimals) {
  uint64_t div = 1;
  for (int i = 0; i < decimals; ++i) div *= 10;
  char b[24];
  auto r = std::to_chars(b, b + sizeof b, scaled / div);
  out.append(b, r.ptr);
  out.push_back('.');
  r = std::to_chars(b, b + sizeof b, scaled % div);
  out.append(static_cast<size_t>(decimals) - static_cast<size_t>(r.ptr - b), '0');
  out.append(b, r.ptr);
}

double pct(uint64_t part, uint64_t whole) { return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole); }
}  // namespace

ChromeTrace::ChromeTrace(const std::string& path, const std::string& process_name) : path_(path), f_(path) {
  if (!f_) throw std::runtime_error("cannot write trace " + path);
  f_ << "{\"displayTimeUnit\":\"ns\",\"traceEvents\":[\n";
  begin_event();
  f_ << "{\"name\":\"process_name\",\"ph\":\"M\",\"pid\":" << kPid << ",\"args\":{\"name\":\"" << process_name << "\"}}";
  thread_name(kFrames, "frames");
  thread_name(kDraws, "draws");
  thread_name(kSwaps, "swap waits");
}

ChromeTrace::~ChromeTrace() = default;

void ChromeTrace::begin_event() {
  if (events_++ > 0) f_ << ",\n";
}

void ChromeTrace::thread_name(int tid, const char* name) {
  begin_event();
  f_ << "{\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":" << kPid << ",\"tid\":" << tid << ",\"args\":{\"name\":\"" << name
     << "\"}}";
}

void ChromeTrace::counter(const char* name, uint64_t ts_ps, const char* const* keys, const double* values, int n) {
  // Integer formatting into one buffer: printf of doubles dominated the run time of traces,
  // which hold hundreds of thousands of these events.
  std::string& b = line_;
  b.assign("{\"name\":\"").append(name).append("\",\"ph\":\"C\",\"pid\":1,\"ts\":");
  append_fixed(b, ts_ps, 6);
  b.append(",\"args\":{");
  for (int i = 0; i < n; ++i) {
    if (i) b.push_back(',');
    b.append("\"").append(keys[i]).append("\":");
    const double v = values[i] < 0 ? 0 : values[i];  // every track counts something non-negative
    append_fixed(b, static_cast<uint64_t>(std::llround(v * 1000.0)), 3);
  }
  b.append("}}");
  begin_event();
  f_.write(b.data(), static_cast<std::streamsize>(b.size()));
}

void ChromeTrace::span(const std::string& name, const char* cat, int tid, uint64_t begin_ps, uint64_t end_ps) {
  begin_event();
  f_ << "{\"name\":\"" << name << "\",\"cat\":\"" << cat << "\",\"ph\":\"X\",\"pid\":" << kPid << ",\"tid\":" << tid
     << ",\"ts\":" << us(begin_ps) << ",\"dur\":" << us(end_ps - begin_ps) << "}";
}

void ChromeTrace::on_sample(const sc::TimingSnapshot& s) {
  // A counter event holds its value until the next one, so each interval's figures are
  // stamped at the interval's start.
  // A counter reset in between makes the interval meaningless: it is skipped.
  if (have_prev_ && s.time_ps > prev_.time_ps && s.cycles >= prev_.cycles) {
    const uint64_t cycles = s.cycles - prev_.cycles, ts = prev_.time_ps;
    const double span_ps = static_cast<double>(s.time_ps - prev_.time_ps);
    static const char* const kUnitKeys[] = {"busy", "starved", "blocked"};
    for (int u = 0; u < sc::kUnitCount; ++u) {
      // Shares of the unit's own accounted time, which is the interval up to each state's
      // rounding to whole cycles: so the three add up to 100 exactly.
      const uint64_t busy = s.unit[u].busy - prev_.unit[u].busy, starved = s.unit[u].starved - prev_.unit[u].starved,
                     blocked = s.unit[u].blocked - prev_.unit[u].blocked, all = busy + starved + blocked;
      const double v[] = {pct(busy, all), pct(starved, all), pct(blocked, all)};
      counter(sc::unit_name(u), ts, kUnitKeys, v, 3);
    }
    static const char* const kMemKeys[] = {"busy"};
    const double busy[] = {std::min(100.0, pct(s.mem_busy_cycles - prev_.mem_busy_cycles, cycles))};
    counter("memory", ts, kMemKeys, busy, 1);
    const char* keys[sc::kClientCount];
    double mbps[sc::kClientCount];
    for (int c = 0; c < sc::kClientCount; ++c) {
      keys[c] = sc::client_name(c);
      mbps[c] = static_cast<double>(s.mem_bytes[c] - prev_.mem_bytes[c]) / span_ps * 1e6;  // bytes/ps -> MB/s
    }
    counter("bandwidth MB/s", ts, keys, mbps, sc::kClientCount);
    static const char* const kFifoKeys[] = {"avg", "max"};
    for (int i = 0; i < sc::kFifoCount; ++i) {
      const std::string name = std::string("fifo ") + sc::fifo_name(i);
      const double v[] = {static_cast<double>(s.fifo[i].area_ps - prev_.fifo[i].area_ps) / span_ps,
                          static_cast<double>(s.fifo[i].max)};
      counter(name.c_str(), ts, kFifoKeys, v, 2);
    }
  }
  prev_ = s;
  have_prev_ = true;
}

void ChromeTrace::on_draw(uint32_t draw, uint64_t begin_ps, uint64_t end_ps) {
  span("draw " + std::to_string(draw), "draw", kDraws, begin_ps, end_ps);
}

void ChromeTrace::on_flip(const sc::FlipRecord& f) {
  span("frame " + std::to_string(f.frame), "frame", kFrames, last_flip_ps_, f.flip_ps);
  if (f.flip_ps > f.ready_ps) span("vsync wait", "swap", kSwaps, f.ready_ps, f.flip_ps);
  last_flip_ps_ = f.flip_ps;
}

void ChromeTrace::finish(const sc::TimingSnapshot& last) {
  if (finished_) return;
  finished_ = true;
  on_sample(last);
  f_ << "\n]}\n";
  f_.flush();
  if (!f_) throw std::runtime_error("cannot write trace " + path_);
}

}  // namespace rg1::traces
