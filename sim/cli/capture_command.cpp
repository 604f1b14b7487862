// rg1 replay and rg1 dump: run a captured register stream on a chip without the driver (to its
// end or to a stop point, on the hardware it was made on or on other hardware, printing the
// chip's state there and trimming the capture to it), or print it as named register accesses
// with the driver's marks and what the validator would refuse.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "driver/validator.h"
#include "rtl_model/chip/functional_chip.h"
#include "sim/capture/capture.h"
#include "sim/capture/trim_range.h"
#include "sim/cli/chip_options.h"
#include "sim/cli/subcommand.h"
#include "sim/compare/png_io.h"
#include "sim/render/functional_bus.h"
#include "sim/render/render.h"
#include "sim/render/render_approx.h"
#include "sim/render/rtl_units.h"
#include "sim/render/tunables.h"

namespace rg1::cli {

namespace {

struct ReplayArgs {
  std::string file;
  std::optional<std::string> fidelity;  // default: the capture's
  std::optional<std::string> out, report, stop, trim, trim_from;
  bool untimed = false, print_state = false;
  ChipArgs chip;  // changes to the hardware the capture was made on
};

// The chip the capture was made on, from its header: every tunable it names, the rtl units.
// A tunable this rg1 does not know (a newer capture) is noted and left at its default.
render::RenderOptions recorded_hardware(const capture::Capture& cap, std::vector<std::string>& rtl_units,
                                        std::vector<std::string>& notes) {
  render::RenderOptions o;
  for (const auto& [k, v] : cap.config.items()) {
    if (k == "rtl_units") {
      if (v.is_array())
        for (const auto& u : v)
          if (u.is_string()) rtl_units.push_back(u.get<std::string>());
      continue;
    }
    if (render::find_tunable(k) == nullptr) {
      notes.push_back("the capture names tunable " + k + ", which this rg1 does not know; it is left at its default");
      continue;
    }
    try {
      render::set_tunable(o, k, v.is_string() ? v.get<std::string>() : v.dump());
    } catch (const std::invalid_argument& e) {
      notes.push_back(std::string("the capture's ") + e.what() + "; the default is used");
    }
  }
  o.memory_bytes = cap.memory_bytes;
  return o;
}

// What differs between the capture's hardware and the replay's, one "name: capture -> replay"
// per item.
std::vector<std::string> hardware_differences(const capture::Capture& cap, const std::string& fidelity,
                                              const std::vector<std::string>& cap_units, const std::vector<std::string>& units,
                                              const render::RenderOptions& replay) {
  std::vector<std::string> d;
  if (fidelity != cap.fidelity) d.push_back("fidelity: " + cap.fidelity + " -> " + fidelity);
  const nlohmann::json now = render::config_json(replay);
  for (const auto& [k, v] : now.items()) {
    const auto it = cap.config.find(k);
    if (it == cap.config.end()) {
      d.push_back(k + ": not in the capture -> " + v.dump());
    } else if (*it != v) {
      d.push_back(k + ": " + it->dump() + " -> " + v.dump());
    }
  }
  if (fidelity == "rtl" && cap.fidelity == "rtl" && units != cap_units) {
    auto join = [](const std::vector<std::string>& v) {
      std::string s;
      for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
      return s.empty() ? std::string("none") : s;
    };
    d.push_back("rtl units: " + join(cap_units) + " -> " + join(units));
  }
  return d;
}

std::string state_text(const std::function<uint32_t(uint32_t)>& reg, uint32_t status, const std::map<std::string, uint64_t>& counters) {
  std::ostringstream o;
  const uint32_t free = regs::status::FIFO_FREE.get(status);
  o << "  " << capture::describe_access(capture::Record(capture::Op::Read, regs::STATUS, status, 0)).substr(2) << "\n";
  o << "  command FIFO: " << (512 - free) << " of 512 entries in use\n";
  o << capture::describe_state(reg);
  o << "counters:\n";
  for (const auto& [name, v] : counters) o << "  " << name << " = " << v << "\n";
  return o.str();
}

int run_replay(const ReplayArgs& a) {
  const capture::Capture cap = capture::read_capture(a.file);
  // The same answer in every fidelity (docs/capture.md): no access, no image to show.
  if (cap.records.empty()) throw capture::CaptureError(a.file + ": the capture holds no accesses; there is nothing to replay");
  const std::string fidelity = a.fidelity.value_or(cap.fidelity);
  const render::Fidelity fid = render::parse_fidelity(fidelity);
  std::vector<std::string> notes, cap_units;
  render::RenderOptions opt = chip_options(a.chip, recorded_hardware(cap, cap_units, notes));
  // The replay shows the last frame and the totals: memory stays flat however many frames
  // the capture holds.
  opt.keep_frames = false;
  opt.keep_history = false;
  std::vector<std::string> units = cap_units;
  if (fid == render::Fidelity::Rtl && cap.fidelity != "rtl") units.clear();  // every unit, as rg1 render's default

  const capture::StopAt stop = a.stop ? capture::parse_stop(*a.stop) : capture::StopAt{};
  const size_t end = capture::stop_end(cap, stop, a.file);
  if (a.trim_from && !a.trim) throw std::invalid_argument("--trim-from needs --trim FILE");
  if (a.trim) {
    const capture::StopAt from = a.trim_from ? capture::parse_stop(*a.trim_from) : capture::StopAt{capture::StopAt::Kind::kRecord, 0};
    const size_t begin = capture::stop_end(cap, from, a.file);
    const capture::Capture t = capture::trim_range(cap, begin, end, a.file);
    capture::write_capture(*a.trim, t);
    const size_t set_up = capture::prologue_records(t);
    std::cout << "rg1 replay: " << *a.trim << ": records " << begin << " to " << end << " of " << cap.records.size() << " (after "
              << capture::stop_text(from) << " to " << capture::stop_text(stop) << ")";
    if (set_up > 0) std::cout << ", after " << set_up << " records that set up the chip's state there";
    std::cout << "\n";
  }

  // On the hardware the capture was made on, the replay must reproduce every read and, in a
  // timed fidelity, every access's time. On other hardware (or --untimed) reads of registers
  // that depend on time differ by nature: they are reported, and what the chip draws is compared.
  const std::vector<std::string> changed = hardware_differences(cap, fidelity, cap_units, units, opt);
  for (const std::string& n : notes) std::cerr << "rg1 replay: note: " << n << "\n";
  if (!changed.empty()) {
    std::cerr << "rg1 replay: note: " << a.file << " was made with rg1 " << cap.rg1_version << " on " << cap.fidelity
              << "; this replay runs on other hardware:\n";
    for (const std::string& c : changed) std::cerr << "  " << c << "\n";
    std::cerr << "  so it runs untimed: reads of STATUS, interrupts, fences, vsyncs and counters may differ and are listed, not fatal\n";
  }
  capture::ReplayOptions ro;
  ro.end = end;
  // A capture trimmed mid-stream starts from a set-up that took no time of its own.
  const size_t set_up = capture::prologue_records(cap);
  if (set_up > 0)
    std::cerr << "rg1 replay: note: " << a.file << " holds records " << cap.trimmed.value("from", 0) << " to "
              << cap.trimmed.value("to", 0) << " of a capture, after " << set_up
              << " records that set up the chip's state there; it replays untimed\n";
  ro.strict = changed.empty() && !a.untimed && set_up == 0;
  const bool timed_capture = cap.records.back().time_ps != 0 || (end > 0 && cap.records[end - 1].time_ps != 0);
  ro.check_time = ro.strict && fid != render::Fidelity::Functional && timed_capture;

  capture::ReplayStats st;
  const auto t0 = std::chrono::steady_clock::now();
  Image img;
  std::optional<render::TimingResult> timing;
  std::string state;
  try {
    if (fid == render::Fidelity::Functional) {
      chip::FunctionalChip chip({opt.memory_bytes, 0, opt.vertex_cache_entries});
      render::FunctionalBus bus(chip);
      st = capture::replay(cap, bus, ro);
      img.rgba = chip.capture_front(img.width, img.height);
      if (a.print_state) {
        render::RenderResult counters;
        const uint32_t status = bus.read32(regs::STATUS);
        render::read_counters(bus, counters);
        state = state_text([&](uint32_t addr) { return chip.processor().reg(addr); }, status, counters.counters);
      }
    } else {
      render::RtlUnitSet rtl;
      if (fid == render::Fidelity::Rtl) {
        rtl = render::make_rtl_units(units);
        opt.timed_units = rtl.pointers();
        opt.memory_model = rtl.memory.get();
      }
      uint32_t status_at_stop = 0;
      Image front;
      std::vector<uint32_t> regs_at_quiet;
      const render::RenderResult r = render::run_approx(
          opt, a.file, opt.memory_bytes,
          [&](driver::Mmio& bus, const std::function<uint64_t()>& now, render::RenderResult&) {
            st = capture::replay(cap, bus, ro, now);
            // The FIFO as the host left it at the stop; the state below is once the chip has
            // done everything the stream sent.
            if (a.print_state) (void)bus.read(regs::STATUS, status_at_stop);
          },
          [&](const chip::CommandProcessor& cp) {
            // The buffer on display once the stream is done: the image of a replay that ends
            // before any flip of its own (a range trimmed from mid-capture, a stop in frame 0).
            front.rgba = chip::read_display_buffer(cp, cp.front_buffer(), front.width, front.height);
            if (!a.print_state) return;
            regs_at_quiet.assign(regs::MEMORY_BASE / 4, 0);
            for (uint32_t i = 0; i < regs::kRegTableSize; ++i)
              if (regs::kRegTable[i].path == regs::Path::kFifo) regs_at_quiet[regs::kRegTable[i].addr / 4] = cp.reg(regs::kRegTable[i].addr);
          });
      img = r.frames.empty() ? front : r.frames.back();
      timing = r.timing;
      if (a.print_state)
        state = state_text([&](uint32_t addr) { return regs_at_quiet[addr / 4]; }, status_at_stop, r.counters);
    }
  } catch (const capture::ReplayMismatch& m) {
    std::cerr << "rg1 replay: " << a.file << ": " << m.what() << "\n";
    return 3;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (a.out) write_png(*a.out, img);
  std::cout << "rg1 replay " << a.file << " (" << fidelity << "): " << st.writes << " writes, " << st.reads << " reads "
            << (ro.strict ? "matched" : "issued") << ", " << st.draws << " draws, " << st.swaps << " swaps";
  if (timing) std::cout << ", " << timing->total_cycles << " cycles";
  std::printf(", wall %.4f s", wall);
  if (a.out) std::cout << " -> " << *a.out;
  std::cout << "\n";
  if (stop.kind != capture::StopAt::Kind::kEnd) {
    const uint64_t t = end > 0 ? cap.records[end - 1].time_ps : 0;
    char at[48];
    std::snprintf(at, sizeof at, "%.6fus", static_cast<double>(t) * 1e-6);
    std::cout << "stopped at " << capture::stop_text(stop) << ": after record " << (end == 0 ? 0 : end - 1) << " of "
              << cap.records.size() << " (recorded at t=" << at << ")\n";
  }
  if (!ro.strict && st.reads_differed + st.differences.size() > 0) {
    std::cout << st.reads_differed << " reads differed from the capture (expected off its hardware or untimed); the first:\n";
    for (const std::string& d : st.differences) std::cout << "  " << d << "\n";
  }
  if (a.print_state) std::cout << "state at " << capture::stop_text(stop) << ":\n" << state;
  if (a.report) {
    nlohmann::json j = {{"capture", a.file}, {"fidelity", fidelity}, {"writes", st.writes}, {"reads", st.reads},
                        {"swaps", st.swaps}, {"draws", st.draws}, {"records", st.records}, {"width", img.width},
                        {"height", img.height}, {"untimed", !ro.strict}, {"reads_differed", st.reads_differed},
                        {"bus_errors", st.bus_errors}, {"bad_values", st.bad_values}, {"hardware_changes", changed},
                        {"stop", capture::stop_text(stop)}, {"wall_seconds", wall}};
    add_provenance(j, "capture", a.file, opt);
    if (timing) {
      j["total_cycles"] = timing->total_cycles;
    } else {
      j["total_cycles"] = nullptr;
    }
    std::ofstream f(*a.report);
    f << j.dump(2) << "\n";
    if (!f) throw std::runtime_error("cannot write " + *a.report);
  }
  // A replay that provoked bus errors or bad values fails and says which accesses.
  if (st.bus_errors + st.bad_values > 0) {
    std::cerr << "rg1 replay: " << a.file << ": the chip refused " << st.bus_errors << " accesses with a bus error and "
              << st.bad_values << " writes as bad values; the first:\n";
    for (const std::string& d : st.refused) std::cerr << "  " << d << "\n";
    return 4;
  }
  return 0;
}

int run_dump(const std::string& file) {
  const capture::Capture cap = capture::read_capture(file);
  std::cout << "# " << file << ": " << cap.records.size() << " records, " << (cap.memory_bytes >> 20) << " MiB board, made with rg1 "
            << cap.rg1_version << " on " << cap.fidelity << "\n";
  std::cout << "# chip: " << cap.config.dump() << "\n";
  // The validator's rules over the stream: every access it would refuse is marked.
  driver::AccessRules rules;
  size_t refused = 0;
  for (size_t i = 0; i < cap.records.size(); ++i) {
    const capture::Record& r = cap.records[i];
    std::string why;
    if (r.op == capture::Op::Write) {
      why = rules.check_write(r.addr, r.data);
    } else if (r.op == capture::Op::Read) {
      why = rules.check_read(r.addr);
      rules.read_done(r.addr, r.data, static_cast<driver::BusResult>(r.result));
    }
    std::cout << capture::describe(i, r);
    if (!why.empty()) {
      std::cout << "   <-- validator: " << why;
      ++refused;
    }
    std::cout << "\n";
  }
  std::cout << "# " << refused << " accesses the validator would refuse\n";
  return 0;
}

}  // namespace

Subcommand add_replay(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* c = app.add_subcommand("replay", "Run a captured register stream on the chip without the driver");
  c->add_option("capture", a->file, "Capture file (.rg1cap, from rg1 render --capture)")->required();
  c->add_option("--fidelity", a->fidelity, "functional | approx | rtl (default: the capture's)");
  c->add_option("--stop-at", a->stop, "Stop after record:N, draw:K (its CMD_DRAW) or frame:F (its CMD_SWAP); draws and frames count from 0, as rg1 dump marks them");
  c->add_flag("--print-state", a->print_state, "At the stop, print STATUS and the FIFO level, every state register decoded and the counters");
  c->add_option("--trim", a->trim, "Write the capture up to the stop (or all of it) to this file");
  c->add_option("--trim-from", a->trim_from,
                "With --trim: start the trimmed capture after record:N, draw:K or frame:F instead of at the beginning; "
                "it opens with the writes that put a reset chip into the state the capture had there");
  c->add_flag("--untimed", a->untimed, "Ignore recorded time: reads of time-dependent registers (STATUS, interrupts, counters) are listed, not fatal");
  c->add_option("--out", a->out, "PNG of what scanout shows at the end");
  c->add_option("--report", a->report, "JSON report file");
  add_chip_options(c, std::shared_ptr<ChipArgs>(a, &a->chip));
  return {c, [a] { return run_replay(*a); }};
}

Subcommand add_dump(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("dump", "Print a capture as named register accesses, one a line, with the driver's marks and what the validator would refuse");
  c->add_option("capture", *file, "Capture file (.rg1cap)")->required();
  return {c, [file] { return run_dump(*file); }};
}

}  // namespace rg1::cli
