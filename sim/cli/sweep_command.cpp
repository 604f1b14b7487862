// rg1 sweep and rg1 sweep-merge: a cartesian product of parameters, run shard by shard (one
// JSON result per point), then merged into one CSV table (sim/render/sweep.h).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sim/cli/commands.h"
#include "sim/cli/subcommand.h"
#include "sim/render/csv_writer.h"
#include "sim/render/pareto.h"
#include "sim/render/pareto_plot.h"
#include "sim/render/sweep.h"
#include "sim/render/tunables.h"
#include "sim/report/html_report.h"
#include "sim/scene/loader.h"

namespace rg1::cli {

namespace fs = std::filesystem;

namespace {

// One result file, written whole or not at all: the text goes to a temporary file beside it and
// is renamed into place, so an interrupted sweep never leaves a half-written point behind.
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    f.close();
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

bool failed(const nlohmann::json& point) { return point.contains("error"); }

std::string first_few(const std::vector<size_t>& v) {
  std::string s;
  for (size_t i = 0; i < v.size() && i < 20; ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + (v.size() > 20 ? ", ..." : "");
}

// Everything a point's result must match to count as already done by an earlier run of the
// same sweep: a different scene, chip or axis list in the same folder is an error, not a reuse.
struct PointKey {
  size_t index = 0, points = 0;
  nlohmann::json params, config;
  std::string scene_crc32;
};

std::optional<nlohmann::json> finished_point(const fs::path& path, const PointKey& key) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  std::ifstream f(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f);
  } catch (const nlohmann::json::parse_error&) {
    return std::nullopt;  // results are renamed into place whole; anything else is redone
  }
  const bool same = j.value("index", size_t{0}) == key.index && j.value("points", size_t{0}) == key.points &&
                    j.value("params", nlohmann::json()) == key.params &&
                    j.value("scene_crc32", std::string()) == key.scene_crc32 &&
                    (!j.contains("config") || j["config"] == key.config);
  if (!same)
    throw std::runtime_error(path.string() + ": a result of a different sweep (scene, chip or parameters differ); "
                             "use another --out-dir or remove it");
  return j;
}

// The command line that runs point i alone in a child process (rg1 sweep ... --point i).
std::vector<std::string> point_command(const SweepArgs& a, size_t i) {
  std::vector<std::string> v = {"rg1", "sweep", a.scene, "--out-dir", a.out_dir, "--point", std::to_string(i)};
  for (const std::string& spec : a.sets) v.insert(v.end(), {"--set", spec});
  if (a.no_golden) v.emplace_back("--no-golden");
  if (a.ideal_samples > 0) v.insert(v.end(), {"--ideal", std::to_string(a.ideal_samples)});
  if (a.chip.chip) v.insert(v.end(), {"--chip", *a.chip.chip});
  for (const auto& [name, value] : a.chip.options) v.insert(v.end(), {render::find_tunable(name)->option(), value});
  return v;
}

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  // The binary itself: each point elaborates its own SystemC kernel, once, in its own process.
  const int rc = posix_spawn(&pid, "/proc/self/exe", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error(std::string("cannot start a point process: ") + std::strerror(rc));
  return pid;
}

std::string last_line(const std::string& path) {
  std::ifstream f(path);
  std::string line, last;
  while (std::getline(f, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

int sweep_command(const SweepArgs& a, std::ostream& out) {
  const scene::Scene s = scene::load_scene(a.scene);
  std::vector<render::SweepAxis> axes;
  for (const std::string& spec : a.sets) axes.push_back(render::parse_axis(spec));
  const auto [k, n] = render::parse_shard(a.shard);
  if (a.jobs < 1) throw std::invalid_argument("-j must be at least 1");
  const render::RenderOptions chip = chip_options(a.chip);
  const std::string scene_crc = file_crc32(a.scene);
  fs::create_directories(a.out_dir);
  const size_t total = render::sweep_size(axes);
  auto path_of = [&](size_t i) { return fs::path(a.out_dir) / ("point_" + std::to_string(i) + ".json"); };
  auto key_of = [&](size_t i) {
    PointKey key{i, total, nlohmann::json(render::sweep_point(axes, i)), nlohmann::json(), scene_crc};
    scene::Scene ps = s;
    render::RenderOptions po = chip;
    render::apply_point(render::sweep_point(axes, i), ps, po);
    key.config = render::config_json(po);
    return key;
  };
  auto run_here = [&](size_t i) {
    nlohmann::json j = render::run_point(s, chip, render::sweep_point(axes, i), i, !a.no_golden, a.ideal_samples);
    j["scene"] = a.scene;
    j["points"] = total;
    j["version"] = RG1_VERSION;
    j["scene_crc32"] = scene_crc;
    write_atomically(path_of(i), j.dump(2) + "\n");
    return j;
  };
  if (a.point) {  // one point, for the parent of a parallel sweep
    if (*a.point >= total) throw std::invalid_argument("--point " + std::to_string(*a.point) + ": the sweep has " + std::to_string(total));
    run_here(*a.point);
    return 0;
  }

  std::vector<size_t> todo, failures;
  size_t in_shard = 0, done_before = 0;
  for (size_t i = k - 1; i < total; i += n) {
    ++in_shard;
    const auto j = finished_point(path_of(i), key_of(i));
    if (j && (failed(*j) || a.ideal_samples == 0 || j->contains("ideal"))) {
      ++done_before;
      if (failed(*j)) failures.push_back(i);
    } else {
      todo.push_back(i);
    }
  }
  out << "rg1 sweep: shard " << k << "/" << n << ": " << in_shard << " points, " << done_before << " already done, "
      << todo.size() << " to run on " << std::min<size_t>(static_cast<size_t>(a.jobs), std::max<size_t>(todo.size(), 1))
      << " process" << (a.jobs > 1 ? "es" : "") << "\n";

  const auto t0 = std::chrono::steady_clock::now();
  size_t finished = 0;
  auto report = [&](size_t i, const nlohmann::json& j) {
    ++finished;
    if (failed(j)) failures.push_back(i);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double left = elapsed / static_cast<double>(finished) * static_cast<double>(todo.size() - finished);
    out << "[" << done_before + finished << "/" << in_shard << " done, " << failures.size() << " failed, "
        << fmt::format("{:.0f}", left) << " s left] point " << i << " " << j["params"].dump() << ": "
        << (failed(j) ? "FAILED: " + j["error"].get<std::string>() : std::to_string(j["cycles"].get<uint64_t>()) + " cycles")
        << std::endl;
  };
  if (a.jobs <= 1) {
    for (const size_t i : todo) report(i, run_here(i));
  } else {
    std::map<pid_t, size_t> running;
    size_t next = 0;
    while (next < todo.size() || !running.empty()) {
      while (next < todo.size() && running.size() < static_cast<size_t>(a.jobs)) {
        const size_t i = todo[next++];
        running[spawn(point_command(a, i), path_of(i).string() + ".log")] = i;
      }
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0) throw std::runtime_error(std::string("waiting for point processes: ") + std::strerror(errno));
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const size_t i = it->second;
      running.erase(it);
      const std::string log = path_of(i).string() + ".log";
      const auto j = finished_point(path_of(i), key_of(i));
      if (j && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        fs::remove(log);
        report(i, *j);
        continue;
      }
      if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGHUP))
        throw std::runtime_error("point " + std::to_string(i) + " was interrupted; run the same command again to resume");
      // The process died without a result (a crash, an exception): that is a failed point too.
      nlohmann::json f = {{"index", i}, {"points", total}, {"params", render::sweep_point(axes, i)}, {"scene", a.scene},
                          {"version", RG1_VERSION}, {"scene_crc32", scene_crc}, {"status", "failed"}};
      f["error"] = (WIFSIGNALED(status) ? "point process killed by signal " + std::to_string(WTERMSIG(status))
                                        : "point process exited with " + std::to_string(WEXITSTATUS(status))) +
                   ": " + last_line(log);
      write_atomically(path_of(i), f.dump(2) + "\n");
      report(i, f);
    }
  }
  std::sort(failures.begin(), failures.end());
  out << "rg1 sweep: shard " << k << "/" << n << ": " << in_shard << " points, " << in_shard - failures.size() << " ok, "
      << failures.size() << " failed (" << finished << " run now, " << done_before << " done before; " << total
      << " in the sweep) into " << a.out_dir << "\n";
  if (failures.empty()) return 0;
  std::cerr << "rg1 sweep: failed points: " << first_few(failures) << (a.keep_going ? " (--keep-going: exit 0)" : "") << "\n";
  return a.keep_going ? 0 : kExitPointsFailed;
}

namespace {

// Every number, boolean and string leaf of a result by its path (as flatten_numbers names
// them), keeping its JSON type so the table writes integers exactly and booleans as booleans.
void flatten_scalars(const nlohmann::json& j, const std::string& at, std::map<std::string, nlohmann::json>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) flatten_scalars(it.value(), at.empty() ? it.key() : at + "." + it.key(), out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) flatten_scalars(j[i], at + "[" + std::to_string(i) + "]", out);
  } else {
    out[at] = j;
  }
}

}  // namespace

namespace {

// "aa=rotated4 pipes=2": the parameters that vary in the sweep (the others say nothing here).
std::string params_label(const nlohmann::json& params, const std::set<std::string>& varying) {
  std::string s;
  for (auto it = params.begin(); it != params.end(); ++it)
    if (varying.count(it.key())) s += (s.empty() ? "" : " ") + it.key() + "=" + it.value().get<std::string>();
  return s;
}

// The Pareto front of image error against the ideal versus simulated frame time (and versus
// wall time): PREFIX.csv lists every measured point with both fronts marked, sorted by frame
// time; PREFIX.svg plots the first.
void write_pareto(const std::map<size_t, nlohmann::json>& points, const std::string& prefix, std::ostream& out) {
  std::vector<render::ParetoPoint> by_frame, by_wall;
  std::vector<const nlohmann::json*> rows;
  std::set<std::string> varying;
  for (const auto& [i, j] : points)
    for (auto it = j["params"].begin(); it != j["params"].end(); ++it)
      if (it.value() != points.begin()->second["params"].value(it.key(), nlohmann::json())) varying.insert(it.key());
  for (const auto& [i, j] : points) {
    if (failed(j) || !j.contains("ideal") || !j.contains("chip_ms")) continue;
    const double err = j["ideal"]["mean_abs_error"].get<double>();
    by_frame.push_back({i, j["chip_ms"].get<double>(), err, params_label(j["params"], varying)});
    by_wall.push_back({i, j["wall_seconds"].get<double>(), err, by_frame.back().label});
    rows.push_back(&j);
  }
  if (rows.empty())
    throw std::runtime_error("--pareto: no point was measured against the ideal; run the sweep with --ideal N");
  const std::vector<bool> front = render::pareto_front(by_frame), front_wall = render::pareto_front(by_wall);
  std::vector<size_t> order(rows.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return by_frame[a].x < by_frame[b].x; });
  std::ofstream f(prefix + ".csv", std::ios::binary);
  render::CsvWriter w(f);
  w.field("index").field("params").field("chip_ms").field("ideal_mean_abs_error").field("ideal_psnr_db").field("wall_seconds");
  w.field("front_frame_time").field("front_wall_time");
  w.end_row();
  size_t on = 0;
  for (const size_t k : order) {
    const nlohmann::json& j = *rows[k];
    w.field(nlohmann::json(by_frame[k].index)).field(by_frame[k].label).field(j["chip_ms"]).field(j["ideal"]["mean_abs_error"]);
    w.field(j["ideal"]["psnr_db"]).field(j["wall_seconds"]).field(nlohmann::json(bool(front[k]))).field(nlohmann::json(bool(front_wall[k])));
    w.end_row();
    on += front[k];
  }
  f.close();
  if (!f) throw std::runtime_error("cannot write " + prefix + ".csv");
  render::write_pareto_plot(prefix + ".svg", by_frame, front,
                            {"image error against the ideal vs simulated frame time", "simulated frame time (ms)",
                             "mean absolute error vs ideal (LSB)"});
  out << "rg1 sweep-merge: Pareto front of " << on << " of " << rows.size() << " points -> " << prefix << ".csv, " << prefix
      << ".svg\n";
}

}  // namespace

int sweep_merge(const std::vector<std::string>& dirs, const std::string& csv, bool keep_going, std::ostream& out,
                const std::string& pareto, const std::string& html) {
  std::map<size_t, nlohmann::json> points;
  size_t total = 0;
  for (const std::string& d : dirs) {
    if (!fs::is_directory(d)) throw std::runtime_error(d + ": not a directory");
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("point_", 0) != 0 || e.path().extension() != ".json") continue;
      std::ifstream f(e.path());
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(f);
      } catch (const nlohmann::json::parse_error& err) {
        throw std::runtime_error(e.path().string() + ": not a sweep result: " + err.what());
      }
      const size_t i = j.at("index").get<size_t>();
      if (points.count(i)) throw std::runtime_error(e.path().string() + ": point " + std::to_string(i) + " appears twice");
      total = std::max(total, j.value("points", size_t{0}));
      points[i] = std::move(j);
    }
  }
  if (points.empty()) throw std::runtime_error("no point_*.json files found");
  std::vector<size_t> missing, failures;
  for (size_t i = 0; i < total; ++i)
    if (!points.count(i)) missing.push_back(i);
  // Columns: index and status, the parameters, every value the results hold (sorted by path),
  // and the error text of failed points last.
  std::set<std::string> params;
  for (const auto& [i, j] : points)
    for (auto it = j["params"].begin(); it != j["params"].end(); ++it) params.insert(it.key());
  std::set<std::string> metrics;
  std::map<size_t, std::map<std::string, nlohmann::json>> values;
  for (const auto& [i, j] : points) {
    nlohmann::json m = j;
    for (const char* key : {"params", "index", "scene", "points", "error", "status", "config", "version", "scene_crc32"}) m.erase(key);
    flatten_scalars(m, "", values[i]);
    for (const auto& [key, v] : values[i]) metrics.insert(key);
    if (failed(j)) failures.push_back(i);
  }
  std::ofstream f(csv, std::ios::binary);  // binary: the CRLF record ends stay as written
  render::CsvWriter w(f);
  w.field("index").field("status");
  for (const std::string& p : params) w.field(p);
  for (const std::string& m : metrics) w.field(m);
  w.field("error");
  w.end_row();
  for (const auto& [i, j] : points) {
    w.field(nlohmann::json(i)).field(failed(j) ? "failed" : "ok");
    for (const std::string& p : params) w.field(j["params"].value(p, nlohmann::json()));
    for (const std::string& m : metrics) {
      const auto it = values[i].find(m);
      w.field(it != values[i].end() ? it->second : nlohmann::json());
    }
    w.field(j.value("error", nlohmann::json()));
    w.end_row();
  }
  f.close();
  if (!f) throw std::runtime_error("cannot write " + csv);
  out << "rg1 sweep-merge: " << points.size() << " of " << total << " points (" << points.size() - failures.size() << " ok, "
      << failures.size() << " failed) -> " << csv << "\n";
  if (!pareto.empty()) write_pareto(points, pareto, out);
  if (!html.empty()) {
    std::vector<nlohmann::json> in_order;
    for (const auto& [i, j] : points) in_order.push_back(j);
    report::write_page(html, report::sweep_page(in_order));
    out << "rg1 sweep-merge: HTML report -> " << html << "\n";
  }
  if (!failures.empty()) std::cerr << "rg1 sweep-merge: " << failures.size() << " points failed: " << first_few(failures) << "\n";
  if (!missing.empty()) {
    std::cerr << "rg1 sweep-merge: " << missing.size() << " points missing: " << first_few(missing) << "\n";
    return kExitPointsMissing;
  }
  return failures.empty() || keep_going ? 0 : kExitPointsFailed;
}

Subcommand add_sweep(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  std::string help = "Parameter to vary, NAME=V1,V2,... (repeatable). Parameters:";
  for (const auto& [n, v] : render::sweep_parameters()) help += " " + n + " (" + v + ");";
  CLI::App* c = app.add_subcommand("sweep", "Run the cartesian product of parameters on the approx chip, one result file per point");
  c->add_option("scene", a->scene, "Scene file (JSON)")->required();
  c->add_option("--set", a->sets, help)->required();
  c->add_option("--shard", a->shard, "Run only the points i with i % n == k-1 (k/n), for job arrays")->default_val("1/1");
  c->add_option("--out-dir", a->out_dir, "Folder for point_<i>.json; points already there are not run again (resume)")
      ->required();
  c->add_option("-j,--jobs", a->jobs, "Points run at once, each in its own rg1 process")->default_val(1);
  c->add_option("--point", a->point, "Run point I alone (what -j runs in each process)")->group("");
  c->add_flag("--no-golden", a->no_golden, "Skip the comparison with the golden model");
  c->add_option("--ideal", a->ideal_samples,
                "Also measure each point against the ideal image with N x N samples per pixel (0: off), for --pareto")
      ->default_val(0);
  add_chip_options(c, std::shared_ptr<ChipArgs>(a, &a->chip), false);
  c->add_flag("--keep-going", a->keep_going, "Exit 0 even when points failed (they are still counted, listed and marked)");
  return {c, [a] { return sweep_command(*a, std::cout); }};
}

Subcommand add_sweep_merge(CLI::App& app) {
  struct MergeArgs {
    std::vector<std::string> dirs;
    std::string csv;
    bool keep_going = false;
    std::string pareto, html;
  };
  auto m = std::make_shared<MergeArgs>();
  CLI::App* c = app.add_subcommand("sweep-merge", "Merge the point files of one or more sweep shards into a CSV table");
  c->add_option("dirs", m->dirs, "Folders with point_<i>.json")->required();
  c->add_option("--csv", m->csv, "Output table")->required();
  c->add_flag("--keep-going", m->keep_going, "Exit 0 even when the table holds failed points");
  c->add_option("--pareto", m->pareto,
                "Write PREFIX.csv and PREFIX.svg: the Pareto front of error against the ideal vs frame time (sweep --ideal N)");
  c->add_option("--html", m->html, "One self-contained HTML page: the error-against-frame-time chart and the points");
  return {c, [m] { return sweep_merge(m->dirs, m->csv, m->keep_going, std::cout, m->pareto, m->html); }};
}

}  // namespace rg1::cli
