#include "sim/render/chip_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/render/tunables.h"
#include "sim/scene/error.h"
#include "sim/scene/json.h"
#include "sim/scene/loader.h"

namespace rg1::render {

namespace fs = std::filesystem;
using scene::SceneError;
using scene::SourcePos;
namespace json = scene::json;

namespace {

fs::path presets_dir() { return fs::path(RG1_CHIPS_DIR); }

bool is_path(const std::string& s) {
  return s.find('/') != std::string::npos || (s.size() > 5 && s.compare(s.size() - 5, 5, ".json") == 0);
}

}  // namespace

std::vector<std::string> chip_presets() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(presets_dir(), ec))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

void parse_chip(const std::string& text, const std::string& file, RenderOptions& o) {
  const json::Node root = json::parse(text, file);
  auto fail = [&](int line, int column, const std::string& msg) { throw SceneError(SourcePos{file, line, column}, msg); };
  if (root.type != json::Type::Object)
    fail(root.line, root.column, "a chip configuration is a JSON object { ... }, got " + json::describe(root));
  std::vector<std::string> known = {"name", "doc"};
  for (const Tunable& t : tunables()) known.emplace_back(t.name);
  for (const json::Member& m : root.members) {
    const json::Node& v = m.value;
    if (m.key.rfind('_', 0) == 0) continue;  // a comment
    if (m.key == "name" || m.key == "doc") {
      if (v.type != json::Type::String) fail(v.line, v.column, m.key + ": expected a string, got " + json::describe(v));
      continue;
    }
    const Tunable* t = find_tunable(m.key);
    if (!t) {
      std::string msg = "unknown chip parameter '" + m.key + "'";
      const std::string guess = scene::suggest_name(m.key, known);
      msg += guess.empty() ? " (the parameters are in docs/exploration.md)" : "; did you mean '" + guess + "'?";
      fail(m.line, m.column, msg);
    }
    if (v.type != json::Type::Number)
      fail(v.line, v.column, m.key + ": expected a number (" + (*t->unit ? std::string(t->unit) + ", " : "") +
                                 t->range_text() + "), got " + json::describe(v));
    try {
      t->set(o, v.number);
    } catch (const std::invalid_argument& e) {
      fail(v.line, v.column, e.what());
    }
  }
  try {
    check_tunables(o);
  } catch (const std::invalid_argument& e) {
    fail(root.line, root.column, e.what());
  }
}

void load_chip(const std::string& file_or_name, RenderOptions& o) {
  std::string path = file_or_name;
  if (!is_path(file_or_name)) {
    path = (presets_dir() / (file_or_name + ".json")).string();
    if (!fs::exists(path)) {
      std::string names;
      for (const std::string& n : chip_presets()) names += (names.empty() ? "" : ", ") + n;
      throw SceneError(SourcePos{file_or_name, 0, 0}, "no chip preset of that name (presets: " + names +
                                                         "; a file path needs a '/' or .json)");
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(SourcePos{path, 0, 0}, "cannot open chip configuration");
  std::ostringstream ss;
  ss << in.rdbuf();
  parse_chip(ss.str(), path, o);
}

}  // namespace rg1::render
