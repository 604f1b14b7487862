#include "traces/chrome_trace.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "rtl_model/sc/region_stats.h"
#include "traces/region_tables.h"
#include "traces/trace_files.h"

namespace rg1::traces {

namespace {
constexpr int kPid = 1;

// Chrome's trace format counts time in microseconds; six decimals keep picoseconds.
double us(uint64_t ps) { return static_cast<double>(ps) * 1e-6; }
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
}  // namespace

ChromeTrace::ChromeTrace(const std::string& path, const std::string& process_name, const std::vector<std::string>& select)
    : path_(path), f_(plain_path(path)) {
  if (!f_) throw std::runtime_error("cannot write trace " + path);
  // The registry's tracks, in its order.
  for (const sc::CounterInfo& c : sc::counter_registry()) {
    if (c.track.empty() || !selected(select, c.track)) continue;
    auto t = std::find_if(tracks_.begin(), tracks_.end(), [&c](const Track& x) { return x.name == c.track; });
    if (t == tracks_.end()) t = tracks_.insert(tracks_.end(), Track{c.track, {}, {}});
    t->series.push_back(&c);
    t->keys.push_back(c.key.c_str());
  }
  f_ << "{\"displayTimeUnit\":\"ns\",\"traceEvents\":[\n";
  begin_event();
  f_ << nlohmann::json{{"name", "process_name"}, {"ph", "M"}, {"pid", kPid}, {"args", {{"name", process_name}}}}.dump();
  for (Family* fam : {&frames_, &draws_, &clears_, &swaps_, &waits_}) {
    thread_name(fam->first_tid, fam->name);
    fam->lane_end_ps.push_back(0);
  }
}

ChromeTrace::~ChromeTrace() = default;

void ChromeTrace::begin_event() {
  if (events_++ > 0) f_ << ",\n";
}

void ChromeTrace::thread_name(int tid, const std::string& name) {
  begin_event();
  f_ << nlohmann::json{{"name", "thread_name"}, {"ph", "M"}, {"pid", kPid}, {"tid", tid}, {"args", {{"name", name}}}}.dump();
  begin_event();
  // Lanes of a family sit together, in order.
  f_ << nlohmann::json{{"name", "thread_sort_index"}, {"ph", "M"}, {"pid", kPid}, {"tid", tid}, {"args", {{"sort_index", tid}}}}
            .dump();
}

void ChromeTrace::counter(const Track& t, uint64_t ts_ps, const sc::TimingSnapshot& a, const sc::TimingSnapshot& b) {
  // Integer formatting into one buffer: printf of doubles dominated the run time of traces,
  // which hold hundreds of thousands of these events.
  std::string& o = line_;
  o.assign("{\"name\":\"").append(t.name).append("\",\"ph\":\"C\",\"pid\":1,\"ts\":");
  append_fixed(o, ts_ps, 6);
  o.append(",\"args\":{");
  for (size_t i = 0; i < t.series.size(); ++i) {
    const sc::CounterInfo& c = *t.series[i];
    if (i) o.push_back(',');
    o.append("\"").append(t.keys[i]).append("\":");
    double v = c.kind == sc::CounterKind::Rate ? c.rate(a, b) : static_cast<double>(c.value(b));
    // Percentages of whole cycles can round a hair past 100.
    if (c.unit == "%") v = std::min(v, 100.0);
    append_fixed(o, static_cast<uint64_t>(std::llround(std::max(v, 0.0) * 1000.0)), 3);
  }
  o.append("}}");
  begin_event();
  f_.write(o.data(), static_cast<std::streamsize>(o.size()));
}

void ChromeTrace::span(const std::string& name, const char* cat, Family& fam, uint64_t begin_ps, uint64_t end_ps,
                       const nlohmann::json& args) {
  // Slices arrive in the order they end, so a lane whose last slice ended by this one's begin
  // keeps its slices apart.
  size_t lane = 0;
  while (lane < fam.lane_end_ps.size() && fam.lane_end_ps[lane] > begin_ps) ++lane;
  if (lane == fam.lane_end_ps.size()) {
    fam.lane_end_ps.push_back(0);
    thread_name(fam.first_tid + static_cast<int>(lane), fam.name + " " + std::to_string(lane + 1));
  }
  fam.lane_end_ps[lane] = end_ps;
  begin_event();
  f_ << nlohmann::json{{"name", name},
                       {"cat", cat},
                       {"ph", "X"},
                       {"pid", kPid},
                       {"tid", fam.first_tid + static_cast<int>(lane)},
                       {"ts", us(begin_ps)},
                       {"dur", us(end_ps - begin_ps)},
                       {"args", args.is_null() ? nlohmann::json::object() : args}}
            .dump();
}

void ChromeTrace::on_sample(const sc::TimingSnapshot& s) {
  // A counter event holds its value until the next one, so each interval's figures are
  // stamped at the interval's start.
  // A counter reset in between makes the interval meaningless: it is skipped.
  if (have_prev_ && s.time_ps > prev_.time_ps && s.cycles >= prev_.cycles)
    for (const Track& t : tracks_) counter(t, prev_.time_ps, prev_, s);
  if (!have_prev_ || s.time_ps >= prev_.time_ps) prev_ = s;
  have_prev_ = true;
}

void ChromeTrace::on_region(const sc::RegionRecord& r) {
  Family& fam = r.kind == sc::RegionKind::Draw ? draws_ : r.kind == sc::RegionKind::Swap ? swaps_ : clears_;
  // The region's statistics ride on its slice, for Perfetto's details pane and `rg1 trace summary`.
  span(r.label(), sc::region_kind_name(r.kind), fam, r.begin_ps, r.end_ps, to_json(region_stats(r)));
}

void ChromeTrace::on_flip(const sc::FlipRecord& f) {
  span("frame " + std::to_string(f.frame), "frame", frames_, last_flip_ps_, f.flip_ps);
  if (f.flip_ps > f.ready_ps) span("vsync wait", "swap", waits_, f.ready_ps, f.flip_ps);
  last_flip_ps_ = f.flip_ps;
}

void ChromeTrace::finish(const sc::TimingSnapshot& last) {
  if (finished_) return;
  finished_ = true;
  on_sample(last);
  f_ << "\n]}\n";
  f_.close();
  if (!f_) throw std::runtime_error("cannot write trace " + path_);
  finish_file(path_);
}

}  // namespace rg1::traces
