#include "sim/render/render_approx.h"

#include <chrono>
#include <memory>

#include "rtl_model/sc/approx_chip.h"
#include "rtl_model/sc/host_cpu.h"
#include "rtl_model/sc/kernel.h"
#include "sim/capture/capture.h"
#include "sim/render/scene_player.h"
#include "traces/chrome_trace.h"
#include "traces/csv_trace.h"

namespace rg1::render {

namespace {

// What scanout showed: the new front buffer at each flip (a debug port, no bus time).
class FrameGrabber final : public sc::TimingObserver {
 public:
  FrameGrabber(const sc::ApproxChip& chip, std::vector<Image>& frames) : chip_(chip), frames_(frames) {}
  void on_flip(const sc::FlipRecord&) override {
    Image img;
    const chip::CommandProcessor& cp = chip_.processor();
    img.rgba = chip::read_display_buffer(cp, cp.front_buffer(), img.width, img.height);
    frames_.push_back(std::move(img));
  }

 private:
  const sc::ApproxChip& chip_;
  std::vector<Image>& frames_;
};

}  // namespace

RenderResult run_approx(const RenderOptions& opt, const std::string& title, uint32_t memory_bytes,
                        const HostProgram& program) {
  RenderResult r;
  TimingResult t;
  const auto t0 = std::chrono::steady_clock::now();
  sc::fresh_kernel();
  sc::ApproxChip chip("rg1", opt.timing, {memory_bytes, opt.fault_color_bias_lsb});
  if (!opt.timed_units.empty()) chip.use_units(opt.timed_units);
  if (!opt.vcd_path.empty()) chip.record_vcd(opt.vcd_path);
  FrameGrabber grabber(chip, r.frames);
  chip.add_observer(&grabber);
  std::unique_ptr<traces::ChromeTrace> trace;
  if (!opt.trace_path.empty()) {
    trace = std::make_unique<traces::ChromeTrace>(opt.trace_path, "RG-1 approx: " + title);
    chip.add_observer(trace.get());
  }
  std::unique_ptr<traces::CsvTrace> csv;
  if (!opt.csv_path.empty()) {
    csv = std::make_unique<traces::CsvTrace>(opt.csv_path);
    chip.add_observer(csv.get());
  }
  capture::Capture cap;
  cap.memory_bytes = memory_bytes;
  size_t run_records = 0;

  sc::HostCpu host("host", opt.timing.bus, [&](sc::HostBus& hb) {
    capture::Recorder recorder(hb, cap, [&hb] { return hb.now_ps(); });
    driver::Mmio& bus = opt.capture_path.empty() ? static_cast<driver::Mmio&>(hb) : recorder;
    program(bus, [&hb] { return hb.now_ps(); }, r);
    // The run ends when the chip has nothing left to do. The tool watches for that without a
    // bus access, so any host program issuing the same accesses (a replay) ends at the same
    // cycle.
    hb.wait_until(chip.quiet_event(), [&chip] { return chip.quiet(); });
    t.end = chip.snapshot();
    run_records = cap.records.size();
    t.host_bus_ps = hb.bus_ps();
    read_counters(hb, r);
  });
  host.socket.bind(chip.socket());
  sc_core::sc_start();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (host.error()) std::rethrow_exception(host.error());

  // The capture ends with the last frame, as in the functional fidelity: what follows is the
  // tool's bookkeeping, not the scene.
  if (!opt.capture_path.empty()) {
    cap.records.resize(run_records);
    capture::write_capture(opt.capture_path, cap);
  }
  if (trace) {
    trace->finish(t.end);
    t.trace_events = trace->events();
  }
  if (csv) csv->finish(t.end);
  r.bus_errors = chip.host().bus_errors();
  t.clock_hz = opt.timing.core_clock_hz;
  t.wall_seconds = r.wall_seconds;
  t.total_cycles = t.end.cycles;
  t.chip_seconds = static_cast<double>(t.end.time_ps) * 1e-12;
  t.real_time_factor = r.wall_seconds > 0 ? t.chip_seconds / r.wall_seconds : 0;
  t.flips = chip.flips();
  r.timing = t;
  return r;
}

RenderResult render_approx(const scene::Scene& s, const RenderOptions& opt) {
  return run_approx(opt, s.path, opt.memory_bytes, [&](driver::Mmio& bus, const std::function<uint64_t()>&, RenderResult& r) {
    driver::Device dev(bus, opt.memory_bytes);
    ScenePlayer player(s, dev);
    player.upload();
    for (int f = 0; f < s.frames; ++f) player.frame(f);
    r.driver = dev.stats();
    r.memory_used = dev.memory_used();
  });
}

}  // namespace rg1::render
