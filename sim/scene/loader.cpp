#include "sim/scene/loader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "sim/input/input_file.h"
#include "sim/input/limits.h"
#include "sim/scene/json.h"
#include "sim/scene/meshes.h"
#include "sim/scene/obj.h"

namespace rg1::scene {

namespace {

using json::Member;
using json::Node;
using json::Type;

// Where NaN and Inf may appear: OptIn values pass them through when the scene sets
// "allow_nonfinite" (stability tests feed them to the chip); Never values (sizes, counts, the
// depth range) have no meaningful non-finite setting, so they are always errors.
enum class NF { OptIn, Never };

// Every bound comes from sim/input/limits.h (docs/robustness.md lists them).
using limits::kMaxJitter;
using limits::kMaxLights;
using limits::kMaxTessellation;  // keeps a typo from asking for a billion triangles
using limits::kMaxViewport;      // the chip's FB_SIZE limit

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string item(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }
std::string place(const std::string& path) { return path.empty() ? "at the top level" : "in " + path; }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The closest option if it is close enough to be a likely typo, else "".
std::string suggest(const std::string& word, const std::vector<std::string>& options) {
  const std::string w = lower(word);
  std::string best;
  size_t best_d = std::numeric_limits<size_t>::max();
  for (const std::string& o : options) {
    const size_t d = edit_distance(w, lower(o));
    if (d < best_d) {
      best_d = d;
      best = o;
    }
  }
  const size_t limit = std::max<size_t>(1, std::min<size_t>(3, word.size() / 3));
  return best_d <= limit ? best : std::string();
}

std::string join(const std::vector<std::string>& items, const char* quote) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) s += ", ";
    s += quote + items[i] + quote;
  }
  return s;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// The literal as the user wrote it, for messages.
std::string spelled(const Node& n) { return n.type == Type::String ? "'" + n.text + "'" : n.text; }

bool is_nonfinite_spelling(const std::string& s) { return s == "nan" || s == "inf" || s == "-inf"; }

bool finite3(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

template <class E>
using EnumTable = std::vector<std::pair<std::string, E>>;

class Loader {
 public:
  Loader(std::string file, std::string base_dir) : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  Scene run(const Node& root) {
    scene_.path = file_;
    scene_.viewport_at = SourcePos{file_, root.line, root.column};  // until a "viewport" is read
    if (root.type != Type::Object)
      fail(root, "a scene file is a JSON object { ... }, got " + json::describe(root));
    // These two shape how everything else is read, wherever they appear in the file.
    if (const Node* n = root.find("allow_nonfinite")) allow_nonfinite_ = boolean(*n, "allow_nonfinite");
    scene_.allow_nonfinite = allow_nonfinite_;
    if (const Node* n = root.find("meshes")) mesh_list(*n, "meshes");

    bool have_objects = false;
    members(root, "",
            {"viewport", "camera", "global_ambient", "meshes", "objects", "lights", "fog", "state",
             "frames", "allow_nonfinite"},
            [&](const Member& m, const std::string& p) {
              if (m.key == "viewport") {
                viewport(m.value, p);
              } else if (m.key == "camera") {
                camera(m.value, p);
              } else if (m.key == "global_ambient") {
                scene_.global_ambient = vec3(m.value, p, NF::OptIn);
              } else if (m.key == "objects") {
                objects(m.value, p);
                have_objects = true;
              } else if (m.key == "lights") {
                lights(m.value, p);
              } else if (m.key == "fog") {
                fog(m.value, p);
              } else if (m.key == "state") {
                state(m.value, p);
              } else if (m.key == "frames") {
                scene_.frames = static_cast<int>(integer(m.value, p, 1, limits::kMaxFrames));
              }
            });
    if (!have_objects)
      fail(root, "the scene has no \"objects\"; it needs at least one, e.g. \"objects\": "
                 "[{\"mesh\": {\"builtin\": \"cube\"}}]");
    return std::move(scene_);
  }

 private:
  std::string file_;
  std::string base_dir_;
  bool allow_nonfinite_ = false;
  Scene scene_;
  uint64_t triangles_ = 0;              // drawn: over all objects so far
  uint64_t defined_triangles_ = 0;      // held: over all meshes defined so far
  size_t listed_meshes_ = 0;            // meshes from the top-level "meshes"; inline ones follow
  std::vector<std::string> mesh_names_;  // of the listed meshes; "" for unnamed

  [[noreturn]] void fail(int line, int column, const std::string& msg) const {
    throw SceneError(SourcePos{file_, line, column}, msg);
  }
  [[noreturn]] void fail(const Node& n, const std::string& msg) const { fail(n.line, n.column, msg); }
  [[noreturn]] void fail_key(const Member& m, const std::string& msg) const {
    fail(m.line, m.column, msg);
  }

  void expect_object(const Node& n, const std::string& path) const {
    if (n.type != Type::Object) fail(n, path + ": expected an object { ... }, got " + json::describe(n));
  }
  void expect_array(const Node& n, const std::string& path, const char* of) const {
    if (n.type != Type::Array)
      fail(n, path + ": expected an array of " + of + ", got " + json::describe(n));
  }

  // Visits the members in file order, so the first problem in the file is the one reported.
  // Keys starting with '_' are comments (JSON has none of its own).
  template <class F>
  void members(const Node& obj, const std::string& path, const std::vector<std::string>& allowed, F&& f) {
    expect_object(obj, path.empty() ? "the scene" : path);
    for (const Member& m : obj.members) {
      if (!m.key.empty() && m.key[0] == '_') continue;
      if (std::find(allowed.begin(), allowed.end(), m.key) == allowed.end()) {
        std::string msg = "unknown key '" + m.key + "' " + place(path);
        const std::string guess = suggest(m.key, allowed);
        if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
        msg += " (valid keys: " + join(allowed, "") + ")";
        fail_key(m, msg);
      }
      f(m, child(path, m.key));
    }
  }

  double number(const Node& n, const std::string& path, NF nf) const {
    if (n.type == Type::Number) return n.number;
    if (n.type == Type::String && is_nonfinite_spelling(n.text)) {
      if (nf == NF::Never)
        fail(n, path + ": must be a finite number, got '" + n.text +
                    "' (\"allow_nonfinite\" does not apply to this value)");
      if (!allow_nonfinite_)
        fail(n, "non-finite value '" + n.text + "' in " + path +
                    "; set \"allow_nonfinite\": true at top level to feed NaN/Inf to the chip");
      if (n.text == "nan") return std::numeric_limits<double>::quiet_NaN();
      return n.text == "inf" ? std::numeric_limits<double>::infinity()
                             : -std::numeric_limits<double>::infinity();
    }
    if (n.type == Type::String) {
      const std::string l = lower(n.text);
      if (l == "nan" || l == "+nan" || l == "-nan" || l == "inf" || l == "+inf" || l == "-inf" ||
          l == "infinity" || l == "+infinity" || l == "-infinity")
        fail(n, path + ": expected a number, got " + json::describe(n) +
                    "; non-finite values are spelled exactly \"nan\", \"inf\" or \"-inf\"");
    }
    fail(n, path + ": expected a number, got " + json::describe(n));
  }

  long long integer(const Node& n, const std::string& path, long long lo, long long hi) const {
    if (n.type == Type::String && is_nonfinite_spelling(n.text))
      fail(n, path + ": must be a finite integer, got '" + n.text +
                  "' (\"allow_nonfinite\" does not apply to this value)");
    if (n.type != Type::Number) fail(n, path + ": expected an integer, got " + json::describe(n));
    if (std::floor(n.number) != n.number) fail(n, path + ": expected an integer, got " + n.text);
    if (n.number < static_cast<double>(lo) || n.number > static_cast<double>(hi))
      fail(n, path + ": must be from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                  n.text);
    return static_cast<long long>(n.number);
  }

  bool boolean(const Node& n, const std::string& path) const {
    if (n.type != Type::Bool) fail(n, path + ": expected true or false, got " + json::describe(n));
    return n.boolean;
  }

  std::string string(const Node& n, const std::string& path) const {
    if (n.type != Type::String) fail(n, path + ": expected a string, got " + json::describe(n));
    return n.text;
  }

  glm::dvec3 vec3(const Node& n, const std::string& path, NF nf) const {
    if (n.type != Type::Array || n.items.size() != 3)
      fail(n, path + ": expected an array of 3 numbers, got " + json::describe(n));
    glm::dvec3 v;
    for (int k = 0; k < 3; ++k)
      v[k] = number(n.items[static_cast<size_t>(k)], item(path, static_cast<size_t>(k)), nf);
    return v;
  }

  template <class E>
  E enumeration(const Node& n, const std::string& path, const EnumTable<E>& table) const {
    std::vector<std::string> names;
    for (const auto& [name, value] : table) names.push_back(name);
    if (n.type != Type::String)
      fail(n, path + ": expected one of " + join(names, "\"") + ", got " + json::describe(n));
    for (const auto& [name, value] : table)
      if (name == n.text) return value;
    std::string msg = path + ": unknown value \"" + n.text + "\"";
    const std::string guess = suggest(n.text, names);
    if (!guess.empty()) msg += "; did you mean \"" + guess + "\"?";
    msg += " (allowed: " + join(names, "\"") + ")";
    fail(n, msg);
  }

  // ---- sections ---------------------------------------------------------------------------

  void viewport(const Node& n, const std::string& path) {
    scene_.viewport_at = SourcePos{file_, n.line, n.column};
    members(n, path, {"width", "height"}, [&](const Member& m, const std::string& p) {
      const int v = static_cast<int>(integer(m.value, p, 1, kMaxViewport));
      (m.key == "width" ? scene_.viewport.width : scene_.viewport.height) = v;
    });
  }

  void camera(const Node& n, const std::string& path) {
    Camera& c = scene_.camera;
    members(n, path, {"eye", "target", "up", "fov_y_deg", "orthographic", "ortho_height", "near", "far"},
            [&](const Member& m, const std::string& p) {
              const Node& v = m.value;
              if (m.key == "eye") {
                c.eye = vec3(v, p, NF::OptIn);
              } else if (m.key == "target") {
                c.target = vec3(v, p, NF::OptIn);
              } else if (m.key == "up") {
                c.up = vec3(v, p, NF::OptIn);
              } else if (m.key == "fov_y_deg") {
                c.fov_y_deg = number(v, p, NF::OptIn);
                if (std::isfinite(c.fov_y_deg) && !(c.fov_y_deg > 0.0 && c.fov_y_deg < 180.0))
                  fail(v, p + ": the vertical field of view must be between 0 and 180 degrees "
                              "(exclusive), got " + spelled(v));
              } else if (m.key == "orthographic") {
                c.orthographic = boolean(v, p);
              } else if (m.key == "ortho_height") {
                c.ortho_height = number(v, p, NF::OptIn);
                if (std::isfinite(c.ortho_height) && !(c.ortho_height > 0.0))
                  fail(v, p + ": must be > 0, got " + spelled(v));
              } else if (m.key == "near") {
                c.near_plane = number(v, p, NF::Never);
                if (!(c.near_plane > 0.0))
                  fail(v, p + ": the near plane distance must be > 0, got " + spelled(v));
              } else if (m.key == "far") {
                c.far_plane = number(v, p, NF::Never);
              }
            });
    const Node* far = n.find("far");
    const Node* near = n.find("near");
    if (!(c.far_plane > c.near_plane)) {
      const std::string msg = child(path, "far") + " (" + fmt(c.far_plane) + (far ? "" : ", the default") +
                              ") must be greater than " + child(path, "near") + " (" +
                              fmt(c.near_plane) + ")";
      fail(far ? *far : *near, msg);
    }
    // lookAt of a camera without a direction, or with up along it, divides by zero.
    if (finite3(c.eye) && finite3(c.target) && finite3(c.up)) {
      const glm::dvec3 dir = c.target - c.eye;
      if (dir == glm::dvec3(0.0)) {
        const Node* at = n.find("target") ? n.find("target") : n.find("eye");
        fail(at ? *at : n, child(path, "target") + " equals " + child(path, "eye") +
                               "; the camera needs a direction to look in");
      }
      const bool parallel =
          c.up == glm::dvec3(0.0) ||
          !(glm::length(glm::cross(glm::normalize(c.up), glm::normalize(dir))) > 1e-12);
      if (parallel) {
        const Node* at = n.find("up") ? n.find("up") : (n.find("target") ? n.find("target") : n.find("eye"));
        fail(at ? *at : n, child(path, "up") + " is zero or parallel to the view direction (" +
                               child(path, "target") + " - " + child(path, "eye") +
                               "); the camera's roll is undefined");
      }
    }
  }

  // ---- meshes -----------------------------------------------------------------------------

  void mesh_list(const Node& n, const std::string& path) {
    expect_array(n, path, "mesh definitions");
    for (size_t i = 0; i < n.items.size(); ++i) {
      const std::string p = item(path, i);
      const Node& def = n.items[i];
      std::string name;
      if (def.type == Type::Object) {
        if (const Node* nn = def.find("name")) {
          name = string(*nn, child(p, "name"));
          for (size_t j = 0; j < mesh_names_.size(); ++j)
            if (!name.empty() && mesh_names_[j] == name)
              fail(*nn, child(p, "name") + ": duplicate mesh name '" + name + "' (also " +
                            item(path, j) + ")");
        }
      }
      scene_.meshes.push_back(mesh_def(def, p, true));
      mesh_names_.push_back(name);
    }
    listed_meshes_ = scene_.meshes.size();
  }

  // Every mesh the file defines is built and held, drawn or not, so their triangles share the
  // scene's budget too.
  Mesh mesh_def(const Node& n, const std::string& path, bool listed) {
    Mesh m = build_mesh(n, path, listed);
    m.defined_at = SourcePos{file_, n.line, n.column};
    m.defined_as = path;
    defined_triangles_ += m.indices.size() / 3;
    if (defined_triangles_ > limits::kMaxSceneTriangles)
      fail(n, path + ": the scene's meshes reach " + std::to_string(defined_triangles_) +
                  " triangles with this one; the limit is " + std::to_string(limits::kMaxSceneTriangles) +
                  " per scene");
    return m;
  }

  Mesh build_mesh(const Node& n, const std::string& path, bool listed) {
    expect_object(n, path);
    const Member* kind = nullptr;
    for (const Member& m : n.members) {
      if (m.key != "builtin" && m.key != "obj" && m.key != "positions") continue;
      if (kind != nullptr)
        fail_key(m, path + ": \"" + m.key + "\" cannot be combined with \"" + kind->key +
                        "\"; a mesh is exactly one of \"builtin\", \"obj\" or \"positions\"");
      kind = &m;
    }
    if (kind == nullptr)
      fail(n, path + ": a mesh needs one of \"builtin\" (cube, sphere, plane), \"obj\" (a file) "
                     "or \"positions\" + \"indices\" (inline)");
    auto keys = [&](std::vector<std::string> k) {
      if (listed) k.push_back("name");
      return k;
    };
    const std::string kp = child(path, kind->key);
    if (kind->key == "builtin") {
      enum class B { Cube, Sphere, Plane };
      const B b = enumeration<B>(kind->value, kp, {{"cube", B::Cube}, {"sphere", B::Sphere}, {"plane", B::Plane}});
      if (b == B::Cube) {
        members(n, path, keys({"builtin"}), [](const Member&, const std::string&) {});
        return make_cube();
      }
      if (b == B::Sphere) {
        int segments = 32, rings = 16;
        members(n, path, keys({"builtin", "segments", "rings"}), [&](const Member& m, const std::string& p) {
          if (m.key == "segments") segments = static_cast<int>(integer(m.value, p, 3, kMaxTessellation));
          if (m.key == "rings") rings = static_cast<int>(integer(m.value, p, 2, kMaxTessellation));
        });
        return make_sphere(segments, rings);
      }
      int subdivisions = 1;
      members(n, path, keys({"builtin", "subdivisions"}), [&](const Member& m, const std::string& p) {
        if (m.key == "subdivisions") subdivisions = static_cast<int>(integer(m.value, p, 1, kMaxTessellation));
      });
      return make_plane(subdivisions);
    }
    if (kind->key == "obj") {
      members(n, path, keys({"obj"}), [](const Member&, const std::string&) {});
      return obj_mesh(kind->value, kp);
    }
    return inline_mesh(n, path, keys({"positions", "normals", "indices"}));
  }

  Mesh obj_mesh(const Node& v, const std::string& path) const {
    const std::string rel = string(v, path);
    if (rel.empty()) fail(v, path + ": the OBJ path is empty");
    std::filesystem::path full(rel);
    if (full.is_relative() && !base_dir_.empty()) full = std::filesystem::path(base_dir_) / full;
    const input::FileText text = input::read_file(full.string(), limits::kMaxObjFileBytes, "OBJ file");
    if (!text.error.empty()) {
      // Relative paths start at the scene file's directory, which the user may not expect.
      const std::string looked = full.string() == rel ? "" : " (looked for '" + full.string() + "')";
      fail(v, path + ": cannot open OBJ file '" + rel + "'" + looked + ": " + text.error);
    }
    Mesh m;
    try {
      m = parse_obj(text.bytes, full.string(), allow_nonfinite_);
    } catch (const SceneError& e) {
      throw SceneError(e.where(), e.message(), SourcePos{file_, v.line, v.column},
                       "in the OBJ file named by " + path);
    }
    if (m.indices.empty()) fail(v, path + ": the OBJ file '" + rel + "' has no faces ('f')");
    m.name = rel;
    return m;
  }

  Mesh inline_mesh(const Node& n, const std::string& path, const std::vector<std::string>& allowed) {
    Mesh mesh;
    mesh.name = "inline";
    const Node* normals = nullptr;
    const Node* indices = nullptr;
    members(n, path, allowed, [&](const Member& m, const std::string& p) {
      if (m.key == "positions") {
        expect_array(m.value, p, "[x, y, z] positions");
        for (size_t i = 0; i < m.value.items.size(); ++i)
          mesh.positions.push_back(vec3(m.value.items[i], item(p, i), NF::OptIn));
      } else if (m.key == "normals") {
        normals = &m.value;
      } else if (m.key == "indices") {
        indices = &m.value;
      }
    });
    const std::string ip = child(path, "indices");
    if (indices == nullptr)
      fail(n, path + ": an inline mesh needs \"indices\", 3 per triangle, counter-clockwise seen from "
                     "the front");
    expect_array(*indices, ip, "vertex indices");
    const size_t count = mesh.positions.size();
    for (size_t i = 0; i < indices->items.size(); ++i) {
      const Node& e = indices->items[i];
      if (e.type == Type::Number && e.number < 0)
        fail(e, item(ip, i) + ": index " + e.text + " is negative; inline indices count from 0 "
                              "(negative indices are an OBJ feature)");
      const long long k = integer(e, item(ip, i), 0, std::numeric_limits<uint32_t>::max());
      if (static_cast<size_t>(k) >= count)
        fail(e, item(ip, i) + ": index " + e.text + " is out of range; the mesh has " +
                    std::to_string(count) + " positions" +
                    (count > 0 ? " (0.." + std::to_string(count - 1) + ")" : ""));
      mesh.indices.push_back(static_cast<uint32_t>(k));
    }
    if (mesh.indices.empty()) fail(*indices, ip + ": empty; a mesh needs at least one triangle");
    if (mesh.indices.size() % 3 != 0)
      fail(*indices, ip + ": has " + std::to_string(mesh.indices.size()) +
                         " entries, not a multiple of 3 (3 per triangle)");
    if (normals != nullptr) {
      const std::string np = child(path, "normals");
      expect_array(*normals, np, "[x, y, z] normals");
      if (normals->items.size() != count)
        fail(*normals, np + ": has " + std::to_string(normals->items.size()) + " normals but there are " +
                           std::to_string(count) + " positions; give one normal per position");
      for (size_t i = 0; i < normals->items.size(); ++i)
        mesh.normals.push_back(vec3(normals->items[i], item(np, i), NF::OptIn));
    } else {
      mesh.normals = compute_smooth_normals(mesh.positions, mesh.indices);
    }
    return mesh;
  }

  // ---- objects ----------------------------------------------------------------------------

  void objects(const Node& n, const std::string& path) {
    expect_array(n, path, "objects");
    if (n.items.empty()) fail(n, path + ": the scene needs at least one object, got an empty array");
    for (size_t i = 0; i < n.items.size(); ++i) {
      const std::string p = item(path, i);
      const Node& on = n.items[i];
      Object o;
      o.name = "object" + std::to_string(i);
      bool have_mesh = false;
      members(on, p, {"name", "mesh", "transform", "material"}, [&](const Member& m, const std::string& q) {
        if (m.key == "name") {
          o.name = string(m.value, q);
        } else if (m.key == "mesh") {
          o.mesh = mesh_ref(m.value, q);
          have_mesh = true;
        } else if (m.key == "transform") {
          o.transform = transform(m.value, q);
        } else if (m.key == "material") {
          o.material = material(m.value, q);
        }
      });
      if (!have_mesh && listed_meshes_ == 0)
        fail(on, p + ": no \"mesh\", and the scene has no \"meshes\" list for the default mesh 0; "
                     "add e.g. \"mesh\": {\"builtin\": \"cube\"}");
      // Every object is drawn in full each frame, so the scene's triangles bound the work of
      // both the chip and the golden model.
      triangles_ += scene_.meshes[o.mesh].indices.size() / 3;
      if (triangles_ > limits::kMaxSceneTriangles)
        fail(on, p + ": the scene reaches " + std::to_string(triangles_) + " triangles with this object; "
                     "the limit is " + std::to_string(limits::kMaxSceneTriangles) + " per scene");
      scene_.objects.push_back(std::move(o));
    }
  }

  uint32_t mesh_ref(const Node& v, const std::string& path) {
    if (v.type == Type::Number) {
      const long long k = integer(v, path, 0, std::numeric_limits<uint32_t>::max());
      if (static_cast<size_t>(k) >= listed_meshes_)
        fail(v, path + ": mesh index " + v.text + " is out of range; the \"meshes\" list has " +
                    std::to_string(listed_meshes_) +
                    (listed_meshes_ == 1 ? " entry" : " entries") +
                    (listed_meshes_ > 0 ? " (0.." + std::to_string(listed_meshes_ - 1) + ")" : ""));
      return static_cast<uint32_t>(k);
    }
    if (v.type == Type::String) {
      std::vector<std::string> names;
      for (size_t j = 0; j < mesh_names_.size(); ++j) {
        if (mesh_names_[j].empty()) continue;
        if (mesh_names_[j] == v.text) return static_cast<uint32_t>(j);
        names.push_back(mesh_names_[j]);
      }
      std::string msg = path + ": no mesh named '" + v.text + "' in \"meshes\"";
      const std::string guess = suggest(v.text, names);
      if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
      msg += names.empty() ? " (no mesh there has a \"name\")" : " (named meshes: " + join(names, "'") + ")";
      fail(v, msg);
    }
    if (v.type == Type::Object) {
      scene_.meshes.push_back(mesh_def(v, path, false));
      return static_cast<uint32_t>(scene_.meshes.size() - 1);
    }
    fail(v, path + ": expected a mesh definition { ... }, the name of an entry in \"meshes\", or its "
                   "index; got " + json::describe(v));
  }

  Transform transform(const Node& n, const std::string& path) {
    Transform t;
    const Member* trs = nullptr;
    const Member* matrix = nullptr;
    members(n, path, {"translate", "rotate_deg", "scale", "spin_deg_per_frame", "matrix"},
            [&](const Member& m, const std::string& p) {
              if (m.key == "matrix") {
                matrix = &m;
              } else if (trs == nullptr) {
                trs = &m;
              }
              if (matrix != nullptr && trs != nullptr)
                fail_key(m, path + ": \"matrix\" cannot be combined with \"" + trs->key +
                                "\"; the matrix is the whole model transform");
              if (m.key == "translate") {
                t.translate = vec3(m.value, p, NF::OptIn);
              } else if (m.key == "rotate_deg") {
                t.rotate_deg = vec3(m.value, p, NF::OptIn);
              } else if (m.key == "spin_deg_per_frame") {
                t.spin_deg_per_frame = vec3(m.value, p, NF::OptIn);
              } else if (m.key == "scale") {
                // A single number is a uniform scale, the common case.
                if (m.value.type == Type::Array) {
                  t.scale = vec3(m.value, p, NF::OptIn);
                } else if (m.value.type == Type::Number || m.value.type == Type::String) {
                  t.scale = glm::dvec3(number(m.value, p, NF::OptIn));
                } else {
                  fail(m.value, p + ": expected a number or an array of 3 numbers, got " +
                                    json::describe(m.value));
                }
              } else if (m.key == "matrix") {
                if (m.value.type != Type::Array || m.value.items.size() != 16)
                  fail(m.value, p + ": expected an array of 16 numbers (4 rows of 4), got " +
                                    json::describe(m.value));
                t.has_matrix = true;
                for (int r = 0; r < 4; ++r)
                  for (int c = 0; c < 4; ++c) {
                    const size_t k = static_cast<size_t>(r * 4 + c);
                    t.matrix[c][r] = number(m.value.items[k], item(p, k), NF::OptIn);  // GLM: [column][row]
                  }
              }
            });
    return t;
  }

  Material material(const Node& n, const std::string& path) {
    Material mat;
    members(n, path, {"emissive", "ambient", "diffuse", "specular", "shininess"},
            [&](const Member& m, const std::string& p) {
              if (m.key == "emissive") mat.emissive = vec3(m.value, p, NF::OptIn);
              if (m.key == "ambient") mat.ambient = vec3(m.value, p, NF::OptIn);
              if (m.key == "diffuse") mat.diffuse = vec3(m.value, p, NF::OptIn);
              if (m.key == "specular") mat.specular = vec3(m.value, p, NF::OptIn);
              if (m.key == "shininess") mat.shininess = number(m.value, p, NF::OptIn);
            });
    return mat;
  }

  void lights(const Node& n, const std::string& path) {
    expect_array(n, path, "lights");
    for (size_t i = 0; i < n.items.size(); ++i) {
      const std::string p = item(path, i);
      if (i >= static_cast<size_t>(kMaxLights))
        fail(n.items[i], p + ": too many lights; the chip has " + std::to_string(kMaxLights) +
                             " light units, so a scene has at most " + std::to_string(kMaxLights));
      Light l;
      members(n.items[i], p,
              {"type", "position", "direction", "diffuse", "specular", "range", "attenuation", "spot_falloff"},
              [&](const Member& m, const std::string& q) {
                const Node& v = m.value;
                if (m.key == "type") {
                  l.type = enumeration<LightType>(v, q, {{"directional", LightType::Directional},
                                                         {"point", LightType::Point},
                                                         {"spot", LightType::Spot}});
                } else if (m.key == "position") {
                  l.position = vec3(v, q, NF::OptIn);
                } else if (m.key == "direction") {
                  l.direction = vec3(v, q, NF::OptIn);
                } else if (m.key == "diffuse") {
                  l.diffuse = vec3(v, q, NF::OptIn);
                } else if (m.key == "specular") {
                  l.specular = vec3(v, q, NF::OptIn);
                } else if (m.key == "range") {
                  l.range = number(v, q, NF::OptIn);
                } else if (m.key == "attenuation") {
                  const glm::dvec3 a = vec3(v, q, NF::OptIn);
                  l.att0 = a.x;
                  l.att1 = a.y;
                  l.att2 = a.z;
                } else if (m.key == "spot_falloff") {
                  l.spot_falloff = number(v, q, NF::OptIn);
                }
              });
      scene_.lights.push_back(l);
    }
  }

  void fog(const Node& n, const std::string& path) {
    Fog& f = scene_.fog;
    members(n, path, {"mode", "start", "end", "density", "color", "per_pixel", "radial"},
            [&](const Member& m, const std::string& p) {
              const Node& v = m.value;
              if (m.key == "mode") {
                f.mode = enumeration<FogMode>(v, p, {{"off", FogMode::Off}, {"linear", FogMode::Linear},
                                                     {"exp", FogMode::Exp}, {"exp2", FogMode::Exp2}});
              } else if (m.key == "start") {
                f.start = number(v, p, NF::OptIn);
              } else if (m.key == "end") {
                f.end = number(v, p, NF::OptIn);
              } else if (m.key == "density") {
                f.density = number(v, p, NF::OptIn);
              } else if (m.key == "color") {
                f.color = vec3(v, p, NF::OptIn);
              } else if (m.key == "per_pixel") {
                f.per_pixel = boolean(v, p);
              } else if (m.key == "radial") {
                f.radial = boolean(v, p);
              }
            });
    // Linear fog with start == end is a step at d = start (docs/arithmetic.md, Fog): both the
    // chip and the golden model define it, so it is not an error.
  }

  void state(const Node& n, const std::string& path) {
    RenderState& s = scene_.state;
    const Node* aa_node = nullptr;
    members(n, path,
            {"shading", "cull", "depth_test", "depth_write", "depth_func", "depth_format", "color_format",
             "dither", "aa", "jitter", "lighting", "specular_needs_ndotl", "local_viewer", "clear_color",
             "clear_depth", "swap_interval", "buffers"},
            [&](const Member& m, const std::string& p) {
              const Node& v = m.value;
              if (m.key == "shading") {
                s.shading = enumeration<Shading>(
                    v, p, {{"flat", Shading::Flat}, {"gouraud", Shading::Gouraud}, {"phong", Shading::Phong}});
              } else if (m.key == "cull") {
                s.cull = enumeration<CullMode>(
                    v, p, {{"none", CullMode::None}, {"back", CullMode::Back}, {"front", CullMode::Front}});
              } else if (m.key == "depth_test") {
                s.depth_test = boolean(v, p);
              } else if (m.key == "depth_write") {
                s.depth_write = boolean(v, p);
              } else if (m.key == "depth_func") {
                s.depth_func = enumeration<DepthFunc>(
                    v, p, {{"never", DepthFunc::Never}, {"less", DepthFunc::Less}, {"equal", DepthFunc::Equal},
                           {"lequal", DepthFunc::LessEqual}, {"greater", DepthFunc::Greater},
                           {"notequal", DepthFunc::NotEqual}, {"gequal", DepthFunc::GreaterEqual},
                           {"always", DepthFunc::Always}});
              } else if (m.key == "depth_format") {
                s.depth_format = enumeration<DepthFormat>(
                    v, p, {{"z16", DepthFormat::Z16}, {"z24", DepthFormat::Z24}, {"z32f", DepthFormat::Z32F}});
              } else if (m.key == "color_format") {
                s.color_format = enumeration<ColorFormat>(
                    v, p, {{"rgba8888", ColorFormat::RGBA8888}, {"rgb565", ColorFormat::RGB565}});
              } else if (m.key == "dither") {
                s.dither = boolean(v, p);
              } else if (m.key == "aa") {
                aa_node = &v;
                s.aa = enumeration<AAMode>(v, p, {{"none", AAMode::None}, {"grid2x2", AAMode::Grid2x2},
                                                  {"grid4x4", AAMode::Grid4x4}, {"rotated4", AAMode::Rotated4},
                                                  {"random", AAMode::Random}, {"quincunx", AAMode::Quincunx}});
              } else if (m.key == "jitter") {
                s.jitter = jitter(v, p);
              } else if (m.key == "lighting") {
                s.lighting = boolean(v, p);
              } else if (m.key == "specular_needs_ndotl") {
                s.specular_needs_ndotl = boolean(v, p);
              } else if (m.key == "local_viewer") {
                s.local_viewer = boolean(v, p);
              } else if (m.key == "clear_color") {
                s.clear_color = vec3(v, p, NF::OptIn);
              } else if (m.key == "clear_depth") {
                s.clear_depth = number(v, p, NF::OptIn);
                if (std::isfinite(s.clear_depth) && !(s.clear_depth >= 0.0 && s.clear_depth <= 1.0))
                  fail(v, p + ": must be from 0 (near) to 1 (far), got " + spelled(v));
              } else if (m.key == "swap_interval") {
                s.swap_interval = static_cast<int>(integer(v, p, 0, limits::kMaxSwapInterval));
              } else if (m.key == "buffers") {
                s.buffers = static_cast<int>(integer(v, p, limits::kMinBuffers, limits::kMaxBuffers));
              }
            });
    if (s.aa == AAMode::Random && s.jitter.empty())
      fail(*aa_node, child(path, "aa") + ": \"random\" needs \"jitter\": 1 to 16 sample offsets [x, y] "
                                         "inside the pixel, in 1/16 pixel (0 to 15 each)");
  }

  std::vector<glm::ivec2> jitter(const Node& n, const std::string& path) const {
    expect_array(n, path, "[x, y] sample offsets");
    if (n.items.empty() || n.items.size() > static_cast<size_t>(kMaxJitter))
      fail(n, path + ": needs 1 to " + std::to_string(kMaxJitter) + " sample offsets, got " +
                  std::to_string(n.items.size()));
    std::vector<glm::ivec2> out;
    for (size_t i = 0; i < n.items.size(); ++i) {
      const Node& e = n.items[i];
      const std::string p = item(path, i);
      if (e.type != Type::Array || e.items.size() != 2)
        fail(e, p + ": expected an array of 2 integers [x, y], got " + json::describe(e));
      glm::ivec2 v;
      for (int k = 0; k < 2; ++k) {
        const Node& c = e.items[static_cast<size_t>(k)];
        const std::string cp = item(p, static_cast<size_t>(k));
        if (c.type == Type::Number && std::floor(c.number) == c.number && (c.number < 0 || c.number > 15))
          fail(c, cp + ": jitter offsets are in 1/16 pixel from 0 to 15, got " + c.text);
        v[k] = static_cast<int>(integer(c, cp, 0, 15));
      }
      out.push_back(v);
    }
    return out;
  }
};

}  // namespace

Scene parse_scene(const std::string& text, const std::string& path_for_messages, const std::string& base_dir) {
  const Node root = json::parse(text, path_for_messages);
  return Loader(path_for_messages, base_dir).run(root);
}

Scene load_scene(const std::string& path) {
  const input::FileText text = input::read_file(path, limits::kMaxSceneFileBytes, "scene file");
  if (!text.error.empty()) throw SceneError(SourcePos{path, 0, 0}, "cannot open scene file: " + text.error);
  return parse_scene(text.bytes, path, std::filesystem::path(path).parent_path().string());
}

std::string suggest_name(const std::string& word, const std::vector<std::string>& options) { return suggest(word, options); }

}  // namespace rg1::scene
