#include "sim/render/sweep.h"

#include "sim/input/limits.h"

#include <cmath>
#include <stdexcept>

#include "rtl_model/sc/work_batch.h"
#include "sim/compare/metrics.h"
#include "sim/golden/golden.h"
#include "sim/render/accuracy.h"
#include "sim/render/tunables.h"

namespace rg1::render {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t at = 0;
  for (;;) {
    const size_t next = s.find(sep, at);
    out.push_back(s.substr(at, next == std::string::npos ? std::string::npos : next - at));
    if (next == std::string::npos) return out;
    at = next + 1;
  }
}

long long to_int(const std::string& name, const std::string& v, long long lo, long long hi) {
  size_t used = 0;
  long long x = 0;
  try {
    x = std::stoll(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || x < lo || x > hi)
    throw std::invalid_argument(name + "=" + v + ": expected a whole number in " + std::to_string(lo) + ".." + std::to_string(hi));
  return x;
}

bool to_bool(const std::string& name, const std::string& v) {
  if (v == "1" || v == "on" || v == "true") return true;
  if (v == "0" || v == "off" || v == "false") return false;
  throw std::invalid_argument(name + "=" + v + ": expected 0 or 1");
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& sweep_parameters() {
  static const std::vector<std::pair<std::string, std::string>> p = [] {
    // The scene's parameters, then every chip tunable from the registry.
    std::vector<std::pair<std::string, std::string>> v = {
        {"swap_interval", "0.." + std::to_string(limits::kMaxSwapInterval)},
        {"aa", "none, grid2x2, grid4x4, rotated4, random, quincunx"},
        {"depth_format", "z16, z24"},
        {"color_format", "rgba8888, rgb565"},
        {"dither", "0, 1"},
        {"shading", "flat, gouraud"},
        {"fog_per_pixel", "0, 1"},
        {"width", "1..2048"},
        {"height", "1..2048"},
    };
    for (const Tunable& t : tunables()) v.emplace_back(t.name, t.range_text());
    return v;
  }();
  return p;
}

scene::AAMode parse_aa_mode(const std::string& s) {
  if (s == "none") return scene::AAMode::None;
  if (s == "grid2x2") return scene::AAMode::Grid2x2;
  if (s == "grid4x4") return scene::AAMode::Grid4x4;
  if (s == "rotated4") return scene::AAMode::Rotated4;
  if (s == "random") return scene::AAMode::Random;
  if (s == "quincunx") return scene::AAMode::Quincunx;
  throw std::invalid_argument("unknown AA mode '" + s + "' (none, grid2x2, grid4x4, rotated4, random, quincunx)");
}

void ensure_jitter(scene::Scene& s) {
  if (s.state.aa == scene::AAMode::Random && s.state.jitter.empty()) s.state.jitter = {{3, 5}, {11, 2}, {6, 13}, {14, 9}};
}

scene::Shading parse_shading(const std::string& s) {
  if (s == "flat") return scene::Shading::Flat;
  if (s == "gouraud") return scene::Shading::Gouraud;
  if (s == "phong") return scene::Shading::Phong;
  throw std::invalid_argument("unknown shading '" + s + "' (flat, gouraud, phong)");
}

SweepAxis parse_axis(const std::string& spec) {
  const size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw std::invalid_argument("--set " + spec + ": expected NAME=V1,V2,...");
  SweepAxis a{spec.substr(0, eq), split(spec.substr(eq + 1), ',')};
  bool known = false;
  std::string names;
  for (const auto& [n, values] : sweep_parameters()) {
    known = known || n == a.name;
    names += (names.empty() ? "" : ", ") + n;
  }
  if (!known) throw std::invalid_argument("--set " + spec + ": unknown parameter '" + a.name + "' (" + names + ")");
  for (const std::string& v : a.values)
    if (v.empty()) throw std::invalid_argument("--set " + spec + ": an empty value");
  // Check every value now, so a typo fails before hours of simulation rather than at its point.
  scene::Scene s;
  RenderOptions o;
  for (const std::string& v : a.values) apply_point({{a.name, v}}, s, o);
  return a;
}

size_t sweep_size(const std::vector<SweepAxis>& axes) {
  size_t n = 1;
  for (const SweepAxis& a : axes) n *= a.values.size();
  return n;
}

std::map<std::string, std::string> sweep_point(const std::vector<SweepAxis>& axes, size_t index) {
  std::map<std::string, std::string> p;
  for (size_t k = axes.size(); k-- > 0;) {
    const size_t n = axes[k].values.size();
    p[axes[k].name] = axes[k].values[index % n];
    index /= n;
  }
  return p;
}

void apply_point(const std::map<std::string, std::string>& point, scene::Scene& s, RenderOptions& o) {
  for (const auto& [name, v] : point) {
    if (find_tunable(name)) {
      set_tunable(o, name, v);
    } else if (name == "swap_interval") {
      o.swap_interval = static_cast<int>(to_int(name, v, 0, limits::kMaxSwapInterval));
    } else if (name == "aa") {
      s.state.aa = parse_aa_mode(v);
      ensure_jitter(s);
    } else if (name == "depth_format") {
      if (v == "z16") {
        s.state.depth_format = scene::DepthFormat::Z16;
      } else if (v == "z24") {
        s.state.depth_format = scene::DepthFormat::Z24;
      } else {
        throw std::invalid_argument("depth_format=" + v + ": expected z16 or z24");
      }
    } else if (name == "color_format") {
      if (v == "rgba8888") {
        s.state.color_format = scene::ColorFormat::RGBA8888;
      } else if (v == "rgb565") {
        s.state.color_format = scene::ColorFormat::RGB565;
      } else {
        throw std::invalid_argument("color_format=" + v + ": expected rgba8888 or rgb565");
      }
    } else if (name == "dither") {
      s.state.dither = to_bool(name, v);
    } else if (name == "shading") {
      s.state.shading = parse_shading(v);
      if (s.state.shading == scene::Shading::Phong) throw std::invalid_argument("shading=phong: the chip shades per vertex");
    } else if (name == "fog_per_pixel") {
      s.fog.per_pixel = to_bool(name, v);
    } else if (name == "width") {
      s.viewport.width = static_cast<int>(to_int(name, v, 1, 2048));
    } else if (name == "height") {
      s.viewport.height = static_cast<int>(to_int(name, v, 1, 2048));
    } else {
      throw std::invalid_argument("unknown sweep parameter '" + name + "'");
    }
  }
}

nlohmann::json run_point(const scene::Scene& base, const RenderOptions& chip, const std::map<std::string, std::string>& point,
                         size_t index, bool golden, int ideal_samples_per_axis) {
  scene::Scene s = base;
  RenderOptions o = chip;
  o.fidelity = Fidelity::Approx;
  o.swap_interval = 0;
  o.keep_frames = false;   // a point is judged on its last frame and its totals
  o.keep_history = false;
  apply_point(point, s, o);
  nlohmann::json j;
  j["index"] = index;
  j["params"] = point;
  try {
    check_tunables(o);  // rules between parameters: a point that breaks one fails, with the rule
    j["config"] = config_json(o);
    const RenderResult r = render_scene(s, o);
    const TimingResult& t = *r.timing;
    j["cycles"] = t.total_cycles;
    j["chip_ms"] = t.chip_seconds * 1e3;
    j["wall_seconds"] = r.wall_seconds;
    j["real_time_factor"] = t.real_time_factor;
    const double cycles = static_cast<double>(t.total_cycles ? t.total_cycles : 1);
    for (int u = 0; u < sc::kUnitCount; ++u) j["busy_pct"][sc::unit_name(u)] = 100.0 * static_cast<double>(t.end.unit[u].busy) / cycles;
    j["busy_pct"]["memory"] = 100.0 * static_cast<double>(t.end.mem_busy_cycles) / cycles;
    if (golden) {
      const golden::Result g = golden::render(s, golden::Options{});
      const Accuracy a = judge(r.frames.back(), g, s.state.color_format == scene::ColorFormat::RGB565);
      j["psnr_db"] = std::isinf(a.cmp.psnr_db) ? nlohmann::json(nullptr) : nlohmann::json(a.cmp.psnr_db);
      j["max_abs_error"] = a.cmp.max_abs_error;
      j["mean_abs_error"] = a.cmp.mean_abs_error;
      j["differing_pixels"] = a.cmp.differing_pixels;
      j["within_bound"] = a.within_bound;
    }
    if (ideal_samples_per_axis > 0) {
      // The ideal image does not depend on AA, formats or fog mode, so every point of a sweep
      // is measured against the same reference and they rank on one axis.
      golden::Options io;
      io.mode = golden::Mode::Ideal;
      io.shading = scene::Shading::Phong;
      io.ideal_samples_per_axis = ideal_samples_per_axis;
      const golden::Result ref = golden::render(s, io, static_cast<int>(r.frames.size()) - 1);
      const Comparison c = compare(ref.image, r.frames.back());
      j["ideal"] = {{"psnr_db", std::isinf(c.psnr_db) ? nlohmann::json(nullptr) : nlohmann::json(c.psnr_db)},
                    {"mean_abs_error", c.mean_abs_error},
                    {"max_abs_error", c.max_abs_error},
                    {"ssim", c.ssim},
                    {"samples_per_axis", ideal_samples_per_axis}};
    }
  } catch (const std::exception& e) {
    j["error"] = e.what();  // e.g. the buffers do not fit the board: a result of the sweep, not a crash
  }
  j["status"] = j.contains("error") ? "failed" : "ok";
  return j;
}

std::pair<size_t, size_t> parse_shard(const std::string& spec) {
  const std::vector<std::string> kn = split(spec, '/');
  if (kn.size() != 2) throw std::invalid_argument("--shard " + spec + ": expected k/n");
  const long long n = to_int("--shard n", kn[1], 1, 1000000);
  const long long k = to_int("--shard k", kn[0], 1, n);
  return {static_cast<size_t>(k), static_cast<size_t>(n)};
}

}  // namespace rg1::render
