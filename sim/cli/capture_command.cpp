// rg1 replay and rg1 dump: run a captured register stream on a chip without the driver, or
// print it as named register accesses.
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "rtl_model/chip/functional_chip.h"
#include "sim/capture/capture.h"
#include "sim/cli/chip_options.h"
#include "sim/cli/subcommand.h"
#include "sim/compare/png_io.h"
#include "sim/render/render.h"
#include "sim/render/render_approx.h"
#include "sim/render/rtl_units.h"
#include "sim/render/functional_bus.h"

namespace rg1::cli {

namespace {

struct ReplayArgs {
  std::string file;
  std::string fidelity = "approx";
  std::optional<std::string> out, report;
  ChipArgs chip;  // the chip to replay on; the board's memory size is the capture's
};

int run_replay(const ReplayArgs& a) {
  const capture::Capture cap = capture::read_capture(a.file);
  const render::Fidelity fid = render::parse_fidelity(a.fidelity);
  // The same answer in every fidelity (docs/capture.md): no access, no image to show.
  if (cap.records.empty()) throw capture::CaptureError(a.file + ": the capture holds no accesses; there is nothing to replay");
  render::RenderOptions opt = chip_options(a.chip);
  opt.memory_bytes = cap.memory_bytes;  // the stream addresses the capture's board
  capture::ReplayStats st;
  Image img;
  std::optional<render::TimingResult> timing;
  try {
    if (fid == render::Fidelity::Functional) {
      chip::FunctionalChip chip({cap.memory_bytes, 0, opt.vertex_cache_entries});
      render::FunctionalBus bus(chip);
      st = capture::replay(cap, bus);
      img.rgba = chip.capture_front(img.width, img.height);
    } else {
      // A capture made in a timed fidelity carries the time of every access: the replay must
      // hit each one, which is what makes its cycle count the original's.
      const bool timed = !cap.records.empty() && cap.records.back().time_ps != 0;
      render::RtlUnitSet units;
      if (fid == render::Fidelity::Rtl) {
        units = render::make_rtl_units({});  // every RTL unit, as rg1 render's default
        opt.timed_units = units.pointers();
        opt.memory_model = units.memory.get();
      }
      const render::RenderResult r = render::run_approx(
          opt, a.file, cap.memory_bytes, [&](driver::Mmio& bus, const std::function<uint64_t()>& now, render::RenderResult&) {
            st = capture::replay(cap, bus, {}, timed ? now : std::function<uint64_t()>());
          });
      if (!r.frames.empty()) img = r.frames.back();
      timing = r.timing;
    }
  } catch (const capture::ReplayMismatch& m) {
    std::cerr << "rg1 replay: " << a.file << ": " << m.what() << "\n";
    return 3;
  }
  if (a.out) write_png(*a.out, img);
  std::cout << "rg1 replay " << a.file << " (" << a.fidelity << "): " << st.writes << " writes, " << st.reads
            << " reads matched, " << st.swaps << " swaps";
  if (timing) std::cout << ", " << timing->total_cycles << " cycles";
  if (a.out) std::cout << " -> " << *a.out;
  std::cout << "\n";
  if (a.report) {
    nlohmann::json j = {{"capture", a.file}, {"fidelity", a.fidelity}, {"writes", st.writes}, {"reads", st.reads},
                        {"swaps", st.swaps}, {"width", img.width}, {"height", img.height}};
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
  return 0;
}

}  // namespace

Subcommand add_replay(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* c = app.add_subcommand("replay", "Run a captured register stream on the chip without the driver");
  c->add_option("capture", a->file, "Capture file (.rg1cap, from rg1 render --capture)")->required();
  c->add_option("--fidelity", a->fidelity, "functional | approx | rtl (a timed capture needs a timed fidelity to reproduce its cycles)")->default_val("approx");
  c->add_option("--out", a->out, "PNG of what scanout shows at the end");
  c->add_option("--report", a->report, "JSON report file");
  add_chip_options(c, std::shared_ptr<ChipArgs>(a, &a->chip));
  return {c, [a] { return run_replay(*a); }};
}

Subcommand add_dump(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("dump", "Print a capture as named register accesses, one a line");
  c->add_option("capture", *file, "Capture file (.rg1cap)")->required();
  return {c, [file] {
            const capture::Capture cap = capture::read_capture(*file);
            std::cout << "# " << *file << ": " << cap.records.size() << " accesses, " << (cap.memory_bytes >> 20)
                      << " MiB board\n";
            for (size_t i = 0; i < cap.records.size(); ++i) std::cout << capture::describe(i, cap.records[i]) << "\n";
            return 0;
          }};
}

}  // namespace rg1::cli
