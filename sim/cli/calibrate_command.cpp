// rg1 calibrate: the cost tables of the RTL-twinned units fitted to the RTL on training scenes,
// written as a chip file (rg1 render --chip FILE), with the error before and after on the
// training and the held-out scenes (sim/calibrate/calibrate.h).
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "sim/calibrate/calibrate.h"
#include "sim/cli/chip_options.h"
#include "sim/cli/subcommand.h"

namespace rg1::cli {

namespace {
struct CalibrateArgs {
  std::vector<std::string> train, hold_out;
  std::string out;
};

// The fit runs every training scene on the RTL and again in approx per parameter, minutes of
// work: a chip file that cannot be written is refused before any of it, not after. Opening for
// append changes nothing in a file that exists, and a file it had to create is removed again.
void check_writable(const std::string& path) {
  std::error_code ec;
  const bool existed = std::filesystem::exists(path, ec);
  errno = 0;
  std::ofstream f(path, std::ios::app);
  if (!f) {
    const int err = errno;
    throw std::runtime_error(path + ": cannot write the chip file" + (err ? std::string(" (") + std::strerror(err) + ")" : "") +
                             "; nothing was run");
  }
  f.close();
  if (!existed) std::filesystem::remove(path, ec);
}
}  // namespace

Subcommand add_calibrate(CLI::App& app) {
  auto a = std::make_shared<CalibrateArgs>();
  auto chip = std::make_shared<ChipArgs>();
  CLI::App* c = app.add_subcommand(
      "calibrate", "Fit the cost tables of the units with an RTL twin to the RTL's busy cycles; write a chip file");
  c->add_option("scenes", a->train, "Training scenes")->required();
  c->add_option("--hold-out", a->hold_out, "Scenes the fit does not see, to report its error on");
  c->add_option("--out", a->out, "Chip file to write (loads with rg1 render --chip FILE)")->required();
  add_chip_options(c, chip);
  return {c, [a, chip] {
            const render::RenderOptions base = chip_options(*chip);
            check_writable(a->out);
            const calibrate::Calibration cal = calibrate::calibrate(a->train, a->hold_out, base, std::cerr);
            const std::string name = std::filesystem::path(a->out).stem().string();
            std::ofstream f(a->out);
            if (!f) throw std::runtime_error(a->out + ": cannot write");
            f << calibrate::chip_json(cal, base, name).dump(1) << "\n";
            if (!f) throw std::runtime_error(a->out + ": write failed");
            calibrate::print_tables(std::cout, cal);
            std::cout << "wrote " << a->out << "\n";
            return 0;
          }};
}

}  // namespace rg1::cli
