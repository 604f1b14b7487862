// Waves.*: rg1 render --wave (an FST of every verilated unit, one file per unit) and --vcd (the
// SystemC model's unit states, FIFO levels and memory busy through sc_trace), both for GTKWave.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/cli/commands.h"
#include "sim/render/rtl_units.h"
#include "tests/rtl/fst_check.h"
#include "tests/sc/approx_test_util.h"

namespace rg1::test {

namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + name; }

// A VCD's declared signals by name (their identifier codes) and every value each one took.
struct Vcd {
  std::map<std::string, std::string> id_of;
  std::map<std::string, std::vector<std::string>> values;  // by identifier
  uint64_t last_time = 0;
};

Vcd read_vcd(const std::string& path) {
  Vcd v;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    std::istringstream in(line);
    std::string tok;
    in >> tok;
    if (tok == "$var") {
      std::string type, width, id, name;
      in >> type >> width >> id >> name;
      v.id_of[name] = id;
    } else if (!tok.empty() && tok[0] == '#') {
      v.last_time = std::stoull(tok.substr(1));
    } else if (!tok.empty() && (tok[0] == 'b' || tok[0] == 'r')) {
      std::string id;
      in >> id;
      v.values[id].push_back(tok.substr(1));
    } else if (tok.size() >= 2 && (tok[0] == '0' || tok[0] == '1')) {
      v.values[tok.substr(1)].push_back(tok.substr(0, 1));
    }
  }
  return v;
}

// The signal took `value` (binary digits as the VCD writes them, leading zeros dropped).
bool took(const Vcd& v, const std::string& name, const std::string& value) {
  const auto id = v.id_of.find(name);
  if (id == v.id_of.end()) return false;
  const auto vals = v.values.find(id->second);
  if (vals == v.values.end()) return false;
  for (std::string x : vals->second) {
    const size_t nz = x.find_first_not_of('0');
    x = nz == std::string::npos ? "0" : x.substr(nz);
    if (x == value) return true;
  }
  return false;
}

void expect_chip_vcd(const std::string& path) {
  const Vcd v = read_vcd(path);
  for (const char* name : {"cp_state", "tnl_state", "setup_state", "raster_state", "zunit_state",
                           "color_state", "cmd_fifo", "tnl_fifo", "zunit_fifo", "color_fifo", "mem_busy"})
    EXPECT_TRUE(v.id_of.count(name)) << path << " declares no " << name;
  EXPECT_GT(v.last_time, 0u);
  // The quad's pixels go through every unit: each was busy (1) and back to starved (0), the
  // FIFO into the Z unit held a batch, the memory worked.
  for (const char* unit : {"cp_state", "tnl_state", "raster_state", "zunit_state", "color_state"}) {
    EXPECT_TRUE(took(v, unit, "1")) << unit << " never busy";
    EXPECT_TRUE(took(v, unit, "0")) << unit << " never starved";
  }
  EXPECT_TRUE(took(v, "zunit_fifo", "1"));
  EXPECT_TRUE(took(v, "mem_busy", "1"));
  EXPECT_TRUE(took(v, "mem_busy", "0"));
}

render::RenderOptions quick() {
  render::RenderOptions o;
  o.swap_interval = 0;
  return o;
}

}  // namespace

TEST(Waves, RtlRenderWritesAnFstPerUnitAndAVcd) {
  const scene::Scene s = quad_scene(0.3, 0.3);
  render::RenderOptions o = quick();
  o.wave_path = temp("rg1_waves.fst");
  o.vcd_path = temp("rg1_waves_rtl.vcd");
  const render::RenderResult r = render_as(s, render::Fidelity::Rtl, o);
  ASSERT_FALSE(r.rtl_units.empty());
  for (const std::string& unit : r.rtl_units) {
    const std::string fst = render::unit_wave_path(o.wave_path, unit);
    EXPECT_EQ(fst, temp("rg1_waves." + unit + ".fst"));
    rtl::test::FstHeader h;
    ASSERT_TRUE(rtl::test::read_fst_header(fst, h)) << fst;
    EXPECT_EQ(h.timescale, -9);
    if (unit == "fog" || unit == "resolve") {  // the quad has no fog and no AA: neither unit is clocked
      EXPECT_EQ(h.end_time, 0u) << fst;
      continue;
    }
    EXPECT_GT(h.end_time, 0u) << fst << ": the unit ran, its clocks are the time";
    EXPECT_EQ(h.end_time % 10, 5u) << fst << ": the last dump is a rising edge";
    EXPECT_GT(h.vars, 10u);
    if (rtl::test::have_fst2vcd()) {
      bool clk = false, valid = false;
      for (const std::string& l : rtl::test::fst_var_lines(fst)) {
        clk = clk || l.find(" clk_i ") != std::string::npos;
        // The pixel units take a stream (in_valid_i), the memory controller a port per client.
        valid = valid || l.find(" in_valid_i ") != std::string::npos || l.find(" req_valid_i") != std::string::npos;
      }
      EXPECT_TRUE(clk && valid) << fst;
    }
  }
  expect_chip_vcd(o.vcd_path);
}

TEST(Waves, ApproxRenderWritesAVcdAndTheDefaultRunNone) {
  const scene::Scene s = quad_scene(0.3, 0.3);
  render::RenderOptions o = quick();
  o.vcd_path = temp("rg1_waves_approx.vcd");
  const render::RenderResult traced = render_as(s, render::Fidelity::Approx, o);
  expect_chip_vcd(o.vcd_path);
  // Tracing only looks: the same cycles without it.
  const render::RenderResult plain = render_as(s, render::Fidelity::Approx, quick());
  EXPECT_EQ(traced.timing->total_cycles, plain.timing->total_cycles);
  EXPECT_EQ(traced.frames.back(), plain.frames.back());
}

TEST(Waves, BadPathsAreClearErrors) {
  const scene::Scene s = quad_scene(0.1, 0.1);
  auto message = [&](render::Fidelity f, const std::string& wave, const std::string& vcd) -> std::string {
    render::RenderOptions o = quick();
    o.wave_path = wave;
    o.vcd_path = vcd;
    try {
      render_as(s, f, o);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string no_dir = "/nonexistent-rg1-dir/";
  EXPECT_NE(message(render::Fidelity::Rtl, no_dir + "w.fst", "").find(no_dir + "w." + render::parse_rtl_units("").front() + ".fst"),
            std::string::npos);
  EXPECT_NE(message(render::Fidelity::Rtl, temp("w.vcd"), "").find("ending in .fst"), std::string::npos);
  EXPECT_NE(message(render::Fidelity::Approx, "", no_dir + "c.vcd").find(no_dir + "c.vcd"), std::string::npos);
  EXPECT_NE(message(render::Fidelity::Approx, "", temp("c.txt")).find("ending in .vcd"), std::string::npos);

  // The command line says which fidelity each needs.
  cli::RenderArgs a;
  a.scene = std::string(RG1_SOURCE_DIR) + "/scenes/demo.json";
  a.no_golden = true;
  a.fidelity = "approx";
  a.wave = temp("w.fst");
  std::ostringstream out;
  EXPECT_THROW(cli::render_command(a, out), std::invalid_argument);
  a.wave.reset();
  a.fidelity = "functional";
  a.vcd = temp("w.vcd");
  EXPECT_THROW(cli::render_command(a, out), std::invalid_argument);
}

}  // namespace rg1::test
