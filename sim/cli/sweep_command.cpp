// rg1 sweep and rg1 sweep-merge: a cartesian product of parameters, run shard by shard (one
// JSON result per point), then merged into one CSV table (sim/render/sweep.h).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/cli/commands.h"
#include "sim/cli/subcommand.h"
#include "sim/render/sweep.h"
#include "sim/scene/loader.h"

namespace rg1::cli {

namespace fs = std::filesystem;

namespace {

struct SweepArgs {
  std::string scene;
  std::vector<std::string> sets;
  std::string shard = "1/1";
  std::string out_dir;
  bool no_golden = false;
};

int run_sweep(const SweepArgs& a) {
  const scene::Scene s = scene::load_scene(a.scene);
  std::vector<render::SweepAxis> axes;
  for (const std::string& spec : a.sets) axes.push_back(render::parse_axis(spec));
  const auto [k, n] = render::parse_shard(a.shard);
  fs::create_directories(a.out_dir);
  const size_t total = render::sweep_size(axes);
  size_t ran = 0;
  for (size_t i = k - 1; i < total; i += n) {
    const auto point = render::sweep_point(axes, i);
    nlohmann::json j = render::run_point(s, point, i, !a.no_golden);
    j["scene"] = a.scene;
    j["points"] = total;
    const std::string path = (fs::path(a.out_dir) / ("point_" + std::to_string(i) + ".json")).string();
    std::ofstream f(path);
    f << j.dump(2) << "\n";
    if (!f) throw std::runtime_error("cannot write " + path);
    std::cout << "point " << i << "/" << total << " " << j["params"].dump() << ": "
              << (j.contains("error") ? "error: " + j["error"].get<std::string>()
                                      : std::to_string(j["cycles"].get<uint64_t>()) + " cycles")
              << "\n";
    ++ran;
  }
  std::cout << "rg1 sweep: shard " << k << "/" << n << " ran " << ran << " of " << total << " points into " << a.out_dir << "\n";
  return 0;
}

}  // namespace

namespace {

std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

}  // namespace

int sweep_merge(const std::vector<std::string>& dirs, const std::string& csv) {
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
  std::vector<size_t> missing;
  for (size_t i = 0; i < total; ++i)
    if (!points.count(i)) missing.push_back(i);
  // Columns: the parameters, then every number the results share, in a fixed order.
  std::set<std::string> params;
  for (const auto& [i, j] : points)
    for (auto it = j["params"].begin(); it != j["params"].end(); ++it) params.insert(it.key());
  std::set<std::string> metrics;
  std::map<size_t, std::map<std::string, double>> values;
  for (const auto& [i, j] : points) {
    nlohmann::json m = j;
    m.erase("params");
    m.erase("index");
    m.erase("scene");
    m.erase("points");
    flatten_numbers(m, "", values[i]);
    for (const auto& [key, v] : values[i]) metrics.insert(key);
  }
  std::ofstream f(csv);
  f << "index";
  for (const std::string& p : params) f << "," << p;
  for (const std::string& m : metrics) f << "," << m;
  f << ",error\n";
  for (const auto& [i, j] : points) {
    f << i;
    for (const std::string& p : params) f << "," << cell(j["params"].value(p, nlohmann::json()));
    for (const std::string& m : metrics) {
      f << ",";
      const auto it = values[i].find(m);
      if (it != values[i].end()) f << it->second;
    }
    f << "," << (j.contains("error") ? cell(j["error"]) : "") << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + csv);
  std::cout << "rg1 sweep-merge: " << points.size() << " of " << total << " points -> " << csv << "\n";
  if (!missing.empty()) {
    std::cerr << "rg1 sweep-merge: " << missing.size() << " points missing (first: " << missing.front() << ")\n";
    return 2;
  }
  return 0;
}

Subcommand add_sweep(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  std::string help = "Parameter to vary, NAME=V1,V2,... (repeatable). Parameters:";
  for (const auto& [n, v] : render::sweep_parameters()) help += " " + n + " (" + v + ");";
  CLI::App* c = app.add_subcommand("sweep", "Run the cartesian product of parameters on the approx chip, one result file per point");
  c->add_option("scene", a->scene, "Scene file (JSON)")->required();
  c->add_option("--set", a->sets, help)->required();
  c->add_option("--shard", a->shard, "Run only the points i with i % n == k-1 (k/n), for job arrays")->default_val("1/1");
  c->add_option("--out-dir", a->out_dir, "Folder for point_<i>.json")->required();
  c->add_flag("--no-golden", a->no_golden, "Skip the comparison with the golden model");
  return {c, [a] { return run_sweep(*a); }};
}

Subcommand add_sweep_merge(CLI::App& app) {
  struct MergeArgs {
    std::vector<std::string> dirs;
    std::string csv;
  };
  auto m = std::make_shared<MergeArgs>();
  CLI::App* c = app.add_subcommand("sweep-merge", "Merge the point files of one or more sweep shards into a CSV table");
  c->add_option("dirs", m->dirs, "Folders with point_<i>.json")->required();
  c->add_option("--csv", m->csv, "Output table")->required();
  return {c, [m] { return sweep_merge(m->dirs, m->csv); }};
}

}  // namespace rg1::cli
