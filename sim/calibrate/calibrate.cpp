#include "sim/calibrate/calibrate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "rtl_model/sc/work_batch.h"
#include "sim/render/rtl_units.h"
#include "sim/render/tunables.h"
#include "sim/scene/loader.h"

namespace rg1::calibrate {

namespace {

const render::Tunable& tunable(const char* name) {
  const render::Tunable* t = render::find_tunable(name);
  if (!t) throw std::logic_error(std::string("calibrate: no tunable ") + name);
  return *t;
}

uint32_t value(const render::RenderOptions& o, const char* name) {
  return static_cast<uint32_t>(std::lround(tunable(name).get(o)));
}

render::RenderOptions with_fidelity(render::RenderOptions o, render::Fidelity f) {
  o.fidelity = f;
  o.swap_interval = 0;  // busy time alone: no waiting for the vertical blank
  o.keep_frames = false;
  if (f != render::Fidelity::Rtl) o.rtl_units.clear();
  return o;
}

// A fit group's busy cycles: a pipeline unit's, or the fog unit's (beside the Z unit, no thread).
uint64_t approx_busy(const render::RenderResult& r, int unit) {
  return unit == kFogUnit ? r.timing->fog_busy_cycles : r.timing->end.unit[unit].busy;
}

SceneFigures measure(const scene::Scene& s, const std::string& path, const render::RenderOptions& o,
                     const SceneFigures* rtl_known) {
  SceneFigures f;
  f.scene = path;
  if (rtl_known) {
    f.rtl = rtl_known->rtl;
    f.memory_rtl = rtl_known->memory_rtl;
    f.frame_rtl = rtl_known->frame_rtl;
  } else {
    // The RTL twins' clocks do not depend on the cost tables they replace, so one rtl run per
    // scene serves before and after.
    const render::RenderResult r = render::render_scene(s, with_fidelity(o, render::Fidelity::Rtl));
    if (!r.timing) throw std::runtime_error(path + ": the rtl run measured no time");
    for (const FitGroup& g : fit_groups()) f.rtl.push_back(approx_busy(r, g.unit));
    f.memory_rtl = r.timing->end.mem_busy_cycles;
    f.frame_rtl = r.timing->total_cycles;
  }
  const render::RenderResult a = render::render_scene(s, with_fidelity(o, render::Fidelity::Approx));
  if (!a.timing) throw std::runtime_error(path + ": the approx run measured no time");
  for (const FitGroup& g : fit_groups()) f.approx.push_back(approx_busy(a, g.unit));
  f.memory_approx = a.timing->end.mem_busy_cycles;
  f.frame_approx = a.timing->total_cycles;
  return f;
}

// Solves the k x k system in place (Gaussian elimination with partial pivoting); false when singular.
bool solve(std::vector<std::vector<double>>& m, std::vector<double>& b) {
  const size_t k = b.size();
  for (size_t c = 0; c < k; ++c) {
    size_t p = c;
    for (size_t r = c + 1; r < k; ++r)
      if (std::fabs(m[r][c]) > std::fabs(m[p][c])) p = r;
    if (std::fabs(m[p][c]) < 1e-12) return false;
    std::swap(m[p], m[c]);
    std::swap(b[p], b[c]);
    for (size_t r = 0; r < k; ++r) {
      if (r == c) continue;
      const double f = m[r][c] / m[c][c];
      for (size_t j = c; j < k; ++j) m[r][j] -= f * m[c][j];
      b[r] -= f * b[c];
    }
  }
  for (size_t c = 0; c < k; ++c) b[c] /= m[c][c];
  return true;
}

}  // namespace

std::vector<uint32_t> fit_unit(const std::vector<Row>& rows, const std::vector<uint32_t>& theta0,
                               const std::vector<const render::Tunable*>& t) {
  const size_t k = theta0.size();
  // Parameters whose work no training scene has stay where they are.
  std::vector<size_t> free;
  for (size_t j = 0; j < k; ++j) {
    bool used = false;
    for (const Row& r : rows) used |= r.work[j] != 0 && r.rtl != 0;
    if (used) free.push_back(j);
  }
  auto predict = [&](const Row& r, const std::vector<double>& th) {
    double a = r.base;
    for (size_t j = 0; j < k; ++j) a += (th[j] - theta0[j]) * r.work[j];
    return a;
  };
  std::vector<double> real(theta0.begin(), theta0.end());
  // Drop the parameter with the least work until the system is solvable (collinear work counts,
  // e.g. one span per triangle, cannot tell the two apart).
  while (!free.empty()) {
    const size_t n = free.size();
    std::vector<std::vector<double>> m(n, std::vector<double>(n, 0.0));
    std::vector<double> b(n, 0.0);
    for (const Row& r : rows) {
      if (r.rtl == 0) continue;
      const double w = 1.0 / (r.rtl * r.rtl);
      // residual at theta0: rtl - base; unknowns: d_j = theta_j - theta0_j
      for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < n; ++j) m[i][j] += w * r.work[free[i]] * r.work[free[j]];
        b[i] += w * r.work[free[i]] * (r.rtl - r.base);
      }
    }
    if (solve(m, b)) {
      for (size_t i = 0; i < n; ++i) real[free[i]] = theta0[free[i]] + b[i];
      break;
    }
    free.pop_back();
  }
  // Whole numbers: every combination of floor - 1 .. ceil + 1 of the real solution within the
  // tunables' ranges; the least worst-scene error wins, then the least sum of squares, then the
  // first in order (so the result does not depend on anything but the inputs).
  std::vector<std::vector<uint32_t>> cand(k);
  for (size_t j = 0; j < k; ++j) {
    const bool is_free = std::find(free.begin(), free.end(), j) != free.end();
    if (!is_free) {
      cand[j] = {theta0[j]};
      continue;
    }
    const double lo = t[j]->min, hi = t[j]->max;
    const double f = std::floor(real[j]);
    for (double v = f - 1; v <= f + 2; ++v)
      if (v >= lo && v <= hi) cand[j].push_back(static_cast<uint32_t>(v));
    if (cand[j].empty()) cand[j] = {static_cast<uint32_t>(std::clamp(std::lround(real[j]), std::lround(lo), std::lround(hi)))};
  }
  std::vector<uint32_t> best = theta0, cur(k);
  double best_max = std::numeric_limits<double>::infinity(), best_sum = best_max;
  std::vector<size_t> idx(k, 0);
  for (;;) {
    std::vector<double> th(k);
    for (size_t j = 0; j < k; ++j) th[j] = cur[j] = cand[j][idx[j]];
    double worst = 0, sum = 0;
    for (const Row& r : rows) {
      if (r.rtl == 0) continue;
      const double e = (predict(r, th) - r.rtl) / r.rtl;
      worst = std::max(worst, std::fabs(e));
      sum += e * e;
    }
    if (worst < best_max - 1e-12 || (worst <= best_max + 1e-12 && sum < best_sum - 1e-15)) {
      best_max = worst;
      best_sum = sum;
      best = cur;
    }
    size_t j = 0;
    while (j < k && ++idx[j] == cand[j].size()) idx[j++] = 0;
    if (j == k) break;
  }
  return best;
}

namespace {

void print_scene(std::ostream& out, const SceneFigures& b, const SceneFigures& a) {
  char line[256];
  std::snprintf(line, sizeof line, "  %s\n    %-8s %12s %12s %9s %12s %9s\n", b.scene.c_str(), "unit", "rtl busy",
                "before", "error", "after", "error");
  out << line;
  auto row = [&](const char* name, uint64_t rtl, uint64_t before, uint64_t after) {
    std::snprintf(line, sizeof line, "    %-8s %12llu %12llu %+8.2f%% %12llu %+8.2f%%\n", name,
                  static_cast<unsigned long long>(rtl), static_cast<unsigned long long>(before),
                  error_pct(before, rtl), static_cast<unsigned long long>(after), error_pct(after, rtl));
    out << line;
  };
  for (size_t g = 0; g < fit_groups().size(); ++g) row(fit_groups()[g].rtl_unit, b.rtl[g], b.approx[g], a.approx[g]);
  row("memory", b.memory_rtl, b.memory_approx, a.memory_approx);
  row("frame", b.frame_rtl, b.frame_approx, a.frame_approx);
}

nlohmann::json scene_json(const SceneFigures& b, const SceneFigures& a) {
  nlohmann::json j = nlohmann::json::object();
  auto add = [&](const char* name, uint64_t rtl, uint64_t before, uint64_t after) {
    j[name] = {{"rtl", rtl},
               {"before", before},
               {"after", after},
               {"before_error_pct", std::round(error_pct(before, rtl) * 100) / 100},
               {"after_error_pct", std::round(error_pct(after, rtl) * 100) / 100}};
  };
  for (size_t g = 0; g < fit_groups().size(); ++g) add(fit_groups()[g].rtl_unit, b.rtl[g], b.approx[g], a.approx[g]);
  add("memory", b.memory_rtl, b.memory_approx, a.memory_approx);
  add("frame", b.frame_rtl, b.frame_approx, a.frame_approx);
  return j;
}

}  // namespace

double error_pct(uint64_t approx, uint64_t rtl) {
  if (rtl == 0) return 0;
  return (static_cast<double>(approx) - static_cast<double>(rtl)) / static_cast<double>(rtl) * 100.0;
}

const std::vector<FitGroup>& fit_groups() {
  static const std::vector<FitGroup> g = {
      {"setup", sc::kSetup, {"cost_setup_per_piece", "cost_setup_per_survivor", "cost_setup_per_plane"}},
      {"raster", sc::kRaster, {"cost_raster_per_triangle", "cost_raster_per_span", "cost_raster_per_row"}},
      // Per span first: with one fogged training scene only one of the two can be told apart,
      // and the unit takes a sample a clock by construction (the later one keeps its value).
      {"fog", kFogUnit, {"cost_fog_per_span", "cost_fog_per_sample"}},
      {"zunit", sc::kZunit, {"cost_z_per_sample", "cost_z_per_span"}},
      {"color", sc::kColor, {"cost_color_per_sample", "cost_color_per_span"}},
  };
  return g;
}

const std::vector<const char*>& memory_choices() {
  static const std::vector<const char*> c = {"memory_span_words", "memory_request_order"};
  return c;
}

Calibration calibrate(const std::vector<std::string>& train, const std::vector<std::string>& hold_out,
                      const render::RenderOptions& base, std::ostream& log) {
  if (train.empty()) throw std::invalid_argument("calibrate needs at least one training scene");
  // Every unit the fit needs runs as RTL, and the SDRAM controller too (its error is reported).
  render::RenderOptions o = base;
  o.rtl_units = render::parse_rtl_units("all");
  Calibration c;
  for (const FitGroup& g : fit_groups())
    for (const char* p : g.params) c.before.emplace_back(p, value(o, p));
  for (const char* p : memory_choices()) c.before.emplace_back(p, value(o, p));

  // Training: the truth and approx at theta0.
  std::vector<scene::Scene> scenes;
  for (size_t s = 0; s < train.size(); ++s) {
    log << "calibrate: " << train[s] << " (training)\n" << std::flush;
    scenes.push_back(scene::load_scene(train[s]));
    c.train_before.push_back(measure(scenes.back(), train[s], o, nullptr));
  }
  // The fit, unit by unit in pipeline order, each measured under the values fitted before it: the
  // Z stage takes the longer of the Z unit's and the fog unit's time per span, so Z's work counts
  // are only right once fog's cost is.
  render::RenderOptions fitted = o;
  for (size_t gi = 0; gi < fit_groups().size(); ++gi) {
    const FitGroup& g = fit_groups()[gi];
    std::vector<Row> rows;
    std::vector<uint32_t> theta0;
    std::vector<const render::Tunable*> ts;
    for (const char* p : g.params) {
      theta0.push_back(value(fitted, p));
      ts.push_back(&tunable(p));
    }
    for (size_t s = 0; s < train.size(); ++s) {
      const double at = static_cast<double>(
          approx_busy(render::render_scene(scenes[s], with_fidelity(fitted, render::Fidelity::Approx)), g.unit));
      std::vector<double> w;
      for (size_t j = 0; j < ts.size(); ++j) {
        render::RenderOptions step = fitted;
        // One step up (down at the top of the range): the change in busy cycles is the work count.
        const bool up = theta0[j] + 1 <= ts[j]->max;
        ts[j]->set(step, up ? theta0[j] + 1.0 : theta0[j] - 1.0);
        const render::RenderResult a = render::render_scene(scenes[s], with_fidelity(step, render::Fidelity::Approx));
        const double d = static_cast<double>(approx_busy(a, g.unit)) - at;
        w.push_back(up ? d : -d);
      }
      rows.push_back({static_cast<double>(c.train_before[s].rtl[gi]), at, w});
    }
    const std::vector<uint32_t> th = fit_unit(rows, theta0, ts);
    for (size_t j = 0; j < th.size(); ++j) ts[j]->set(fitted, th[j]);
  }
  // The memory model's structural switches: every combination of their allowed values on every
  // training scene (approx runs only: the controller's cycles do not depend on them); the least
  // worst error of the memory's busy cycles wins, then the least sum of squares, then the first.
  auto measure_training = [&](const render::RenderOptions& opt) {
    std::vector<SceneFigures> v;
    for (size_t s = 0; s < train.size(); ++s) v.push_back(measure(scenes[s], train[s], opt, &c.train_before[s]));
    return v;
  };
  std::vector<SceneFigures> after;
  {
    std::vector<const render::Tunable*> ts;
    for (const char* p : memory_choices()) ts.push_back(&tunable(p));
    std::vector<size_t> idx(ts.size(), 0);
    double best_max = std::numeric_limits<double>::infinity(), best_sum = best_max;
    render::RenderOptions best = fitted;
    for (;;) {
      render::RenderOptions trial = fitted;
      for (size_t j = 0; j < ts.size(); ++j) ts[j]->set(trial, ts[j]->allowed[idx[j]]);
      std::vector<SceneFigures> m = measure_training(trial);
      double worst = 0, sum = 0;
      for (const SceneFigures& f : m) {
        const double e = error_pct(f.memory_approx, f.memory_rtl);
        worst = std::max(worst, std::fabs(e));
        sum += e * e;
      }
      if (worst < best_max - 1e-9 || (worst <= best_max + 1e-9 && sum < best_sum - 1e-9)) {
        best_max = worst;
        best_sum = sum;
        best = trial;
        after = std::move(m);
      }
      size_t j = 0;
      while (j < ts.size() && ++idx[j] == ts[j]->allowed.size()) idx[j++] = 0;
      if (j == ts.size()) break;
    }
    fitted = best;
  }
  for (const FitGroup& g : fit_groups())
    for (const char* p : g.params) c.after.emplace_back(p, value(fitted, p));
  for (const char* p : memory_choices()) c.after.emplace_back(p, value(fitted, p));
  render::check_tunables(fitted);

  // After, measured (not predicted): approx again under the fitted parameters (the last choice's
  // winning runs are those).
  c.train_after = after.empty() ? measure_training(fitted) : std::move(after);
  for (const std::string& h : hold_out) {
    log << "calibrate: " << h << " (held out)\n" << std::flush;
    const scene::Scene sc = scene::load_scene(h);
    c.hold_before.push_back(measure(sc, h, o, nullptr));
    c.hold_after.push_back(measure(sc, h, fitted, &c.hold_before.back()));
  }
  return c;
}

render::RenderOptions apply(const Calibration& c, render::RenderOptions base) {
  for (const auto& [name, v] : c.after) tunable(name.c_str()).set(base, v);
  return base;
}

nlohmann::json chip_json(const Calibration& c, const render::RenderOptions& base, const std::string& name) {
  const render::RenderOptions fitted = apply(c, base);
  const nlohmann::json now = render::config_json(fitted), defaults = render::config_json(render::RenderOptions{});
  nlohmann::json j = nlohmann::json::object();
  j["name"] = name;
  std::string scenes;
  for (const SceneFigures& f : c.train_before) scenes += (scenes.empty() ? "" : ", ") + f.scene;
  j["doc"] = "Cost tables fitted to the RTL by rg1 calibrate on " + scenes + ".";
  for (const auto& [key, v] : now.items()) {
    const bool is_fitted = std::any_of(c.after.begin(), c.after.end(), [&](const auto& p) { return p.first == key; });
    if (is_fitted || defaults.value(key, nlohmann::json()) != v) j[key] = v;
  }
  nlohmann::json cal = {{"before", nlohmann::json::object()}, {"train", nlohmann::json::object()},
                        {"hold_out", nlohmann::json::object()}};
  for (const auto& [p, v] : c.before) cal["before"][p] = v;
  for (size_t s = 0; s < c.train_before.size(); ++s)
    cal["train"][c.train_before[s].scene] = scene_json(c.train_before[s], c.train_after[s]);
  for (size_t s = 0; s < c.hold_before.size(); ++s)
    cal["hold_out"][c.hold_before[s].scene] = scene_json(c.hold_before[s], c.hold_after[s]);
  j["_calibration"] = cal;
  return j;
}

void print_tables(std::ostream& out, const Calibration& c) {
  out << "fitted parameters (before -> after):\n";
  for (size_t i = 0; i < c.after.size(); ++i)
    out << "  " << c.after[i].first << ": " << c.before[i].second << " -> " << c.after[i].second << "\n";
  out << "training scenes (busy cycles; error = (approx - rtl) / rtl):\n";
  for (size_t s = 0; s < c.train_before.size(); ++s) print_scene(out, c.train_before[s], c.train_after[s]);
  if (!c.hold_before.empty()) out << "held-out scenes:\n";
  for (size_t s = 0; s < c.hold_before.size(); ++s) print_scene(out, c.hold_before[s], c.hold_after[s]);
}

}  // namespace rg1::calibrate
