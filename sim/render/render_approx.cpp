#include "sim/render/render_approx.h"

#include <pthread.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <deque>
#include <exception>
#include <memory>
#include <optional>

#include "platform/approx_board.h"
#include "rtl_model/sc/approx_chip.h"
#include "rtl_model/sc/host_cpu.h"
#include "rtl_model/sc/kernel.h"
#include "driver/validator.h"
#include "sim/capture/capture.h"
#include "sim/render/scene_player.h"
#include "traces/chrome_trace.h"
#include "traces/csv_trace.h"
#include "traces/timeline.h"
#include "traces/trace_files.h"

// RG1_CALLGRIND_RUN (a CMake option): callgrind counts instructions between the two toggles
// only, so `valgrind --tool=callgrind --collect-atstart=no` measures the run without start-up,
// tear-down or the tool. A function-name toggle cannot do this: the kernel's coroutines switch
// stacks under callgrind's call tracking.
#ifdef RG1_CALLGRIND_RUN
#include <valgrind/callgrind.h>
#define RG1_RUN_MARK() CALLGRIND_TOGGLE_COLLECT
#else
#define RG1_RUN_MARK() ((void)0)
#endif

// AddressSanitizer's fiber interface, declared weak as libsystemc declares it: present only
// when the program links the ASan runtime, null (and never called) otherwise.
extern "C" {
void __sanitizer_start_switch_fiber(void** fake_stack_save, const void* bottom, size_t size) __attribute__((weak));
void __sanitizer_finish_switch_fiber(void* fake_stack_save, const void** bottom_old, size_t* size_old) __attribute__((weak));
}

namespace rg1::render {

namespace {

// libsystemc 2.3.4 tells ASan about each switch between its QuickThreads coroutines (weak
// __sanitizer_*_switch_fiber calls), but when the kernel hands control back to sc_start's
// caller, ASan is left believing that the main thread runs on the last coroutine's stack. The
// first throw (or longjmp) on the main stack afterwards then asks ASan to unpoison "from here
// to the stack top" with a top on the heap: ASan refuses ("ignoring requested
// __asan_handle_no_return"), the unwound frames stay poisoned, and the next throw reports a
// stack-buffer-overflow in its own sigaltstack call, hiding the tool's message
// (docs/robustness.md). Announcing a switch to the main thread's real stack puts ASan's record
// right again; it is called on the main stack each time sc_start returns.
void tell_asan_we_are_on_the_main_stack() {
  if (__sanitizer_start_switch_fiber == nullptr || __sanitizer_finish_switch_fiber == nullptr) return;
  pthread_attr_t attr;
  if (pthread_getattr_np(pthread_self(), &attr) != 0) return;
  void* bottom = nullptr;
  size_t size = 0;
  const bool ok = pthread_attr_getstack(&attr, &bottom, &size) == 0;
  pthread_attr_destroy(&attr);
  if (!ok) return;
  void* fake_stack = nullptr;
  __sanitizer_start_switch_fiber(&fake_stack, bottom, size);
  __sanitizer_finish_switch_fiber(fake_stack, nullptr, nullptr);
}

// CPU time of the calling thread, which runs every SystemC process.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// sc_start on the caller's (main) stack, with ASan's view of that stack restored afterwards.
void run_kernel() {
  sc_core::sc_start();
  tell_asan_we_are_on_the_main_stack();
}

// What scanout showed: the new front buffer at each flip (a debug port, no bus time). Frames
// for a sink wait in `pending` while the kernel pauses (sc_pause at the end of this delta
// cycle), so the sink runs on the caller's stack and the simulation resumes where it was; a
// pause changes no simulated time. Without a sink and without keep_frames only the last frame
// is wanted; with two or three buffers nothing draws into the one on display, so the last flip's
// frame is what the display shows when the run is over, and it is read once then (grab_last)
// instead of at every flip. Reading a frame is the tool's work, not the chip's: its
// time counts with the sink's, outside the run's wall time.
class FrameGrabber final : public sc::TimingObserver {
 public:
  FrameGrabber(const sc::ApproxChip& chip, const RenderOptions& opt, RenderResult& r) : chip_(chip), opt_(opt), r_(r) {}
  bool wants_samples() const override { return false; }
  bool wants_regions() const override { return false; }
  void on_flip(const sc::FlipRecord&) override {
    if (!opt_.on_frame && !opt_.keep_frames && chip_.processor().reg(regs::BUFFER_COUNT) > 1) {
      ++r_.frame_count;
      last_unread_ = true;
      return;
    }
    last_unread_ = false;
    const auto s0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_seconds();
    Image img = read_front();
    if (opt_.on_frame) {
      pending.push_back(std::move(img));
      sc_core::sc_pause();
    } else {
      keep(std::move(img));
      ++r_.frame_count;
    }
    tool_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    tool_cpu_seconds += thread_cpu_seconds() - c0;
  }

  // Hands the waiting frames to the sink, in order; true if there were any.
  bool drain() {
    const bool any = !pending.empty();
    while (!pending.empty()) {
      Image img = std::move(pending.front());
      pending.pop_front();
      const auto s0 = std::chrono::steady_clock::now();
      const double c0 = thread_cpu_seconds();
      opt_.on_frame(static_cast<int>(r_.frame_count), img);
      keep(std::move(img));
      ++r_.frame_count;
      tool_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
      tool_cpu_seconds += thread_cpu_seconds() - c0;
    }
    return any;
  }

  // After the run, when frames were only counted: the last one, as the display shows it.
  void grab_last() {
    if (!last_unread_) return;
    const auto s0 = std::chrono::steady_clock::now();
    keep(read_front());
    tool_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
  }

  // The sink's time (a golden comparison, a PNG) and the frame reads, wall and CPU: not the
  // render's.
  double tool_seconds = 0, tool_cpu_seconds = 0;

 private:
  Image read_front() const {
    Image img;
    const chip::CommandProcessor& cp = chip_.processor();
    img.rgba = chip::read_display_buffer(cp, cp.front_buffer(), img.width, img.height);
    return img;
  }
  void keep(Image img) {
    if (opt_.keep_frames || r_.frames.empty()) {
      r_.frames.push_back(std::move(img));
    } else {
      r_.frames.back() = std::move(img);
    }
  }

  const sc::ApproxChip& chip_;
  const RenderOptions& opt_;
  RenderResult& r_;
  std::deque<Image> pending;
  bool last_unread_ = false;  // the last flip was counted, its frame not read
};

}  // namespace

RenderResult run_approx(const RenderOptions& opt, const std::string& title, uint32_t memory_bytes,
                        const HostProgram& program, const QuietInspector& at_quiet) {
  RenderResult r;
  TimingResult t;
  const auto t0 = std::chrono::steady_clock::now();
  sc::fresh_kernel();
  sc::ApproxChip chip("rg1", opt.timing, {memory_bytes, opt.fault_color_bias_lsb, opt.vertex_cache_entries});
  if (!opt.timed_units.empty()) chip.use_units(opt.timed_units);
  chip.keep_history(opt.keep_history);
  if (opt.memory_model) chip.use_memory(opt.memory_model);
  FrameGrabber grabber(chip, opt, r);
  if (!opt.vcd_path.empty()) chip.record_vcd(opt.vcd_path);
  chip.add_observer(&grabber);
  std::unique_ptr<traces::ChromeTrace> trace;
  if (!opt.trace_path.empty()) {
    trace = std::make_unique<traces::ChromeTrace>(opt.trace_path, "RG-1 approx: " + title,
                                                  traces::split_select(opt.trace_select));
    chip.add_observer(trace.get());
  }
  std::unique_ptr<traces::CsvTrace> csv;
  if (!opt.csv_path.empty()) {
    csv = std::make_unique<traces::CsvTrace>(opt.csv_path, traces::split_select(opt.trace_select));
    chip.add_observer(csv.get());
  }
  std::unique_ptr<traces::SampleHistory> history;
  if (opt.keep_samples > 0) {
    history = std::make_unique<traces::SampleHistory>(std::max<size_t>(opt.keep_samples, 2));
    chip.add_observer(history.get());
  }
  RenderOptions header_opt = opt;
  header_opt.memory_bytes = memory_bytes;
  const bool rtl = !opt.timed_units.empty() || opt.memory_model != nullptr;
  capture::Capture cap = capture_header(header_opt, rtl ? "rtl" : "approx");
  if (rtl) cap.config["rtl_units"] = opt.rtl_units;
  size_t run_records = 0;

  sc::HostCpu host("host", opt.timing.bus, [&](sc::HostBus& hb) {
    platform::ApproxMmio chip_bus(hb, chip);
    // The recorder and the validator exist only when asked for: the validator's register map
    // (half a megabyte, zeroed) would otherwise be first touched inside every run.
    std::optional<capture::Recorder> recorder;
    if (!opt.capture_path.empty()) recorder.emplace(chip_bus, cap, [&hb] { return hb.now_ps(); });
    driver::Mmio& recorded = recorder ? static_cast<driver::Mmio&>(*recorder) : chip_bus;
    std::optional<driver::ValidatingMmio> validator;
    if (opt.validate) validator.emplace(recorded);
    driver::Mmio& bus = validator ? static_cast<driver::Mmio&>(*validator) : recorded;
    program(bus, [&hb] { return hb.now_ps(); }, r);
    // The run ends when the chip has nothing left to do. The tool watches for that without a
    // bus access, so any host program issuing the same accesses (a replay) ends at the same
    // cycle.
    hb.wait_until(chip.quiet_event(), [&chip] { return chip.quiet(); });
    t.end = chip.snapshot();
    if (at_quiet) at_quiet(chip.processor());
    t.fog_busy_cycles = chip.fog_busy_cycles();
    t.resolve_busy_cycles = chip.resolve_busy_cycles();
    chip.detach_observers();  // the traces end with this snapshot, not with the bookkeeping after it
    run_records = cap.records.size();
    t.host_bus_ps = hb.bus_ps();
    read_counters(chip_bus, r);
  });
  host.socket.bind(chip.socket());
  // Start-up ends here: the kernel elaborates the modules and makes every thread's coroutine
  // now, without running any process, so the run's wall time (and the real-time factor) starts
  // with the simulation itself. Start-up (a fresh kernel context, the modules, the chip's video
  // memory zeroed and first touched) counts in RenderResult::wall_seconds only.
  sc_core::sc_get_curr_simcontext()->initialize(true);
  chip.map_video_memory();
  const auto t_run = std::chrono::steady_clock::now();
  const double cpu_run = thread_cpu_seconds();
  RG1_RUN_MARK();
  // The kernel returns for a frame the sink should see (a pause) or at the end of the run (the
  // host's sc_stop, or nothing left to do). A sink that throws ends the run.
  std::exception_ptr sink_error;
  for (;;) {
    run_kernel();
    try {
      if (!grabber.drain()) break;
    } catch (...) {
      sink_error = std::current_exception();
      break;
    }
    if (sc_core::sc_get_status() != sc_core::SC_PAUSED) break;
  }
  RG1_RUN_MARK();
  const double cpu_end = thread_cpu_seconds();
  const auto t_end = std::chrono::steady_clock::now();
  const double run_seconds = std::chrono::duration<double>(t_end - t_run).count() - grabber.tool_seconds;
  r.wall_seconds = std::chrono::duration<double>(t_end - t0).count() - grabber.tool_seconds;
  if (host.error()) std::rethrow_exception(host.error());
  if (sink_error) std::rethrow_exception(sink_error);
  grabber.grab_last();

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
  if (history) {
    history->finish(t.end);
    t.samples = history->samples();
  }
  r.bus_errors = chip.host().bus_errors();
  t.clock_hz = opt.timing.core_clock_hz;
  t.wall_seconds = run_seconds;
  t.cpu_seconds = cpu_end - cpu_run - grabber.tool_cpu_seconds;
  t.total_cycles = t.end.cycles;
  t.chip_seconds = static_cast<double>(t.end.time_ps) * 1e-12;
  t.real_time_factor = run_seconds > 0 ? t.chip_seconds / run_seconds : 0;
  t.flip_summary = chip.flip_summary();
  t.flips.assign(chip.flips().begin(), chip.flips().end());
  if (opt.keep_history) {
    t.flip_snapshots.assign(chip.flip_snapshots().begin(), chip.flip_snapshots().end());
    t.regions.assign(chip.regions().begin(), chip.regions().end());
  }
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
