#include "sim/scene/obj.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <vector>

#include "sim/input/input_file.h"
#include "sim/input/limits.h"
#include "sim/scene/meshes.h"

namespace rg1::scene {

namespace {

struct Token {
  std::string_view text;
  size_t offset;  // into the whole file, to compute the column only when an error needs it
};

// A face corner whose positive indices are checked once the whole file is read, since OBJ lets
// a face refer to vertices defined further down.
struct Corner {
  long long v = 0;    // 1-based, resolved
  long long vt = 0;   // 0: none
  long long vn = 0;   // 0: none
  size_t v_offset = 0, vt_offset = 0, vn_offset = 0;
  int line = 0;
};

class ObjParser {
 public:
  ObjParser(const std::string& text, const std::string& file, bool allow_nonfinite)
      : s_(text), file_(file), allow_nonfinite_(allow_nonfinite) {}

  Mesh run() {
    size_t start = 0;
    while (start <= s_.size()) {
      size_t end = s_.find('\n', start);
      if (end == std::string::npos) end = s_.size();
      ++line_;
      line_start_ = start;
      statement(start, end);
      start = end + 1;
    }
    check_indices();
    return build();
  }

 private:
  const std::string& s_;
  const std::string& file_;
  bool allow_nonfinite_;
  int line_ = 0;
  size_t line_start_ = 0;
  std::vector<glm::dvec3> positions_;
  std::vector<glm::dvec3> normals_;
  long long texcoords_ = 0;
  uint64_t triangles_ = 0;          // of the faces read so far, once fan-triangulated
  std::vector<Corner> corners_;     // all corners of all faces, in order
  std::vector<uint32_t> face_size_;  // corners per face

  int column_of(size_t offset, int* line_out) const {
    // Offsets of deferred errors lie on earlier lines; find that line's start.
    size_t ls = s_.rfind('\n', offset == 0 ? 0 : offset - 1);
    ls = (ls == std::string::npos || offset == 0) ? 0 : ls + 1;
    int col = 1;
    for (size_t k = ls; k < offset; ++k)
      if ((static_cast<unsigned char>(s_[k]) & 0xC0) != 0x80) ++col;
    if (line_out != nullptr) {
      int line = 1;
      for (size_t k = 0; k < ls; ++k)
        if (s_[k] == '\n') ++line;
      *line_out = line;
    }
    return col;
  }

  [[noreturn]] void fail(size_t offset, const std::string& msg) const {
    int line = 0;
    const int col = column_of(offset, &line);
    throw SceneError(SourcePos{file_, line, col}, msg);
  }

  static bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

  void statement(size_t begin, size_t end) {
    std::vector<Token> tok;
    size_t k = begin;
    // No statement has more than a face's keyword and corners: a longer line is refused from
    // what fits, so a giant line never becomes a giant token list.
    const size_t max_tokens = static_cast<size_t>(limits::kMaxFaceCorners) + 2;
    while (k < end && tok.size() < max_tokens) {
      while (k < end && space(s_[k])) ++k;
      if (k >= end || s_[k] == '#') break;  // a comment runs to the end of the line
      const size_t t0 = k;
      while (k < end && !space(s_[k]) && s_[k] != '#') ++k;
      tok.push_back({std::string_view(s_).substr(t0, k - t0), t0});
    }
    if (tok.empty()) return;
    const std::string_view kw = tok[0].text;
    if (kw == "v") {
      // x y z, optionally w (rational curves only, meaningless for polygons) or an r g b colour
      // as some scanners write it; both extras are dropped.
      const size_t n = tok.size() - 1;
      if (n != 3 && n != 4 && n != 6 && n != 7) {
        if (n < 3)
          fail(tok[0].offset, "a vertex ('v') needs 3 coordinates, got " + std::to_string(n));
        fail(tok[4].offset, "a vertex ('v') has x y z, optionally w or r g b; got " +
                                std::to_string(n) + " numbers");
      }
      glm::dvec3 p;
      for (int c = 0; c < 3; ++c) p[c] = number(tok[static_cast<size_t>(c) + 1], true);
      for (size_t c = 4; c < tok.size(); ++c) number(tok[c], false);
      bound(positions_.size(), tok[0].offset, "vertices ('v')");
      positions_.push_back(p);
    } else if (kw == "vn") {
      if (tok.size() != 4)
        fail(tok.size() > 4 ? tok[4].offset : tok[0].offset,
             "a normal ('vn') needs exactly 3 numbers, got " + std::to_string(tok.size() - 1));
      glm::dvec3 nrm;
      for (int c = 0; c < 3; ++c) nrm[c] = number(tok[static_cast<size_t>(c) + 1], true);
      bound(normals_.size(), tok[0].offset, "normals ('vn')");
      normals_.push_back(nrm);
    } else if (kw == "vt") {
      if (tok.size() < 2) fail(tok[0].offset, "a texture coordinate ('vt') needs at least 1 number");
      bound(static_cast<size_t>(texcoords_), tok[0].offset, "texture coordinates ('vt')");
      ++texcoords_;  // counted only so that face indices into it can be checked
    } else if (kw == "f") {
      face(tok);
    } else if (kw == "o" || kw == "g" || kw == "s" || kw == "usemtl" || kw == "mtllib") {
      // Grouping and materials: the scene file gives each object one material.
    } else if (kw == "l" || kw == "p") {
      fail(tok[0].offset, std::string("OBJ ") + (kw == "l" ? "lines" : "points") + " ('" +
                              std::string(kw) + "') are not supported; RG-1 draws triangles only");
    } else if (kw == "vp" || kw == "cstype" || kw == "deg" || kw == "curv" || kw == "curv2" ||
               kw == "surf" || kw == "bmat" || kw == "step" || kw == "parm" || kw == "trim" ||
               kw == "hole" || kw == "end") {
      fail(tok[0].offset, "OBJ free-form geometry ('" + std::string(kw) +
                              "') is not supported; export the model as polygons");
    } else {
      fail(tok[0].offset, "unknown OBJ statement '" + std::string(kw) +
                              "'; expected v, vn, vt, f, o, g, s, usemtl, mtllib or a # comment");
    }
  }

  double number(const Token& t, bool keep) const {
    std::string_view sv = t.text;
    if (!sv.empty() && sv[0] == '+') sv.remove_prefix(1);  // from_chars rejects a leading '+'
    double v = 0.0;
    const auto r = std::from_chars(sv.data(), sv.data() + sv.size(), v);
    if (r.ec == std::errc::result_out_of_range) {
      const bool tiny = sv.find("e-") != std::string_view::npos ||
                        sv.find("E-") != std::string_view::npos;
      if (!tiny) fail(t.offset, "number '" + std::string(t.text) + "' does not fit a double");
      v = 0.0;
    } else if (r.ec != std::errc() || r.ptr != sv.data() + sv.size()) {
      fail(t.offset, "expected a number, got '" + std::string(t.text) + "'");
    }
    if (keep && !std::isfinite(v) && !allow_nonfinite_)
      fail(t.offset, "non-finite value '" + std::string(t.text) +
                         "' in the OBJ file; set \"allow_nonfinite\": true at the top level of "
                         "the scene to feed NaN/Inf to the chip");
    return v;
  }

  // Parses one index of a corner; count is how many elements of that kind exist so far.
  long long index(std::string_view part, size_t offset, long long count, const char* kind) const {
    long long v = 0;
    const auto r = std::from_chars(part.data(), part.data() + part.size(), v);
    if (r.ec != std::errc() || r.ptr != part.data() + part.size() || part.empty())
      fail(offset, std::string("expected a ") + kind + " index, got '" + std::string(part) + "'");
    if (v == 0) fail(offset, std::string("OBJ indices start at 1; ") + kind + " index 0 is invalid");
    if (v < 0) {
      const long long resolved = count + v + 1;
      if (resolved < 1)
        fail(offset, std::string(kind) + " index " + std::to_string(v) + " reaches before the first " +
                         kind + "; only " + std::to_string(count) + " defined so far");
      return resolved;
    }
    return v;
  }

  // Refuses the next element of a kind that already has the most a mesh may hold.
  void bound(size_t have, size_t offset, const char* what) const {
    if (have >= static_cast<size_t>(limits::kMaxObjElements))
      fail(offset, std::string("too many ") + what + "; an OBJ mesh has at most " +
                       std::to_string(limits::kMaxObjElements));
  }

  void face(const std::vector<Token>& tok) {
    if (tok.size() < 4)
      fail(tok[0].offset, "a face ('f') needs at least 3 corners, got " + std::to_string(tok.size() - 1));
    const size_t corners = tok.size() - 1;
    if (corners > static_cast<size_t>(limits::kMaxFaceCorners))
      fail(tok[static_cast<size_t>(limits::kMaxFaceCorners) + 1].offset,
           "a face ('f') has more than " + std::to_string(limits::kMaxFaceCorners) +
               " corners, the limit (split the polygon)");
    // Fan triangulation makes corners - 2 triangles; the mesh's total is bounded like a scene's.
    triangles_ += corners - 2;
    if (triangles_ > limits::kMaxSceneTriangles)
      fail(tok[0].offset, "the OBJ file reaches " + std::to_string(triangles_) +
                              " triangles at this face; the limit is " +
                              std::to_string(limits::kMaxSceneTriangles) + " per scene");
    for (size_t c = 1; c < tok.size(); ++c) {
      const std::string_view t = tok[c].text;
      const size_t s1 = t.find('/');
      const size_t s2 = s1 == std::string_view::npos ? s1 : t.find('/', s1 + 1);
      if (s2 != std::string_view::npos && t.find('/', s2 + 1) != std::string_view::npos)
        fail(tok[c].offset, "a face corner is v, v/vt, v//vn or v/vt/vn; got '" + std::string(t) + "'");
      Corner k;
      k.line = line_;
      const std::string_view pv = t.substr(0, s1);
      k.v_offset = tok[c].offset;
      k.v = index(pv, k.v_offset, static_cast<long long>(positions_.size()), "vertex");
      if (s1 != std::string_view::npos) {
        const std::string_view pt = t.substr(s1 + 1, s2 == std::string_view::npos ? s2 : s2 - s1 - 1);
        k.vt_offset = tok[c].offset + s1 + 1;
        if (!pt.empty()) k.vt = index(pt, k.vt_offset, texcoords_, "texture coordinate");
        if (s2 != std::string_view::npos) {
          const std::string_view pn = t.substr(s2 + 1);
          k.vn_offset = tok[c].offset + s2 + 1;
          k.vn = index(pn, k.vn_offset, static_cast<long long>(normals_.size()), "normal");
        } else if (pt.empty()) {
          fail(k.vt_offset, "empty texture coordinate index in '" + std::string(t) + "'");
        }
      }
      corners_.push_back(k);
    }
    face_size_.push_back(static_cast<uint32_t>(tok.size() - 1));
  }

  void check_indices() const {
    const auto nv = static_cast<long long>(positions_.size());
    const auto nn = static_cast<long long>(normals_.size());
    for (const Corner& k : corners_) {
      if (k.v > nv)
        fail(k.v_offset, "vertex index " + std::to_string(k.v) + " is out of range; the file has " +
                             std::to_string(nv) + " vertices ('v')");
      if (k.vt > texcoords_)
        fail(k.vt_offset, "texture coordinate index " + std::to_string(k.vt) +
                              " is out of range; the file has " + std::to_string(texcoords_) +
                              " texture coordinates ('vt')");
      if (k.vn > nn)
        fail(k.vn_offset, "normal index " + std::to_string(k.vn) + " is out of range; the file has " +
                              std::to_string(nn) + " normals ('vn')");
    }
  }

  Mesh build() const {
    Mesh m;
    m.name = file_;
    // Position-index triangles, for the smooth normals of corners that have no vn.
    std::vector<uint32_t> by_position;
    std::vector<const Corner*> tri_corners;
    size_t first = 0;
    for (uint32_t n : face_size_) {
      for (uint32_t j = 1; j + 1 < n; ++j) {
        for (size_t c : {first, first + j, first + j + 1}) {
          tri_corners.push_back(&corners_[c]);
          by_position.push_back(static_cast<uint32_t>(corners_[c].v - 1));
        }
      }
      first += n;
    }
    bool any_without_normal = false;
    for (const Corner& k : corners_) any_without_normal = any_without_normal || k.vn == 0;
    std::vector<glm::dvec3> smooth;
    if (any_without_normal) smooth = compute_smooth_normals(positions_, by_position);

    std::unordered_map<uint64_t, uint32_t> vertex_of;
    for (const Corner* k : tri_corners) {
      const uint64_t key = (static_cast<uint64_t>(k->v) << 32) | static_cast<uint64_t>(k->vn);
      auto [it, fresh] = vertex_of.emplace(key, static_cast<uint32_t>(m.positions.size()));
      if (fresh) {
        m.positions.push_back(positions_[static_cast<size_t>(k->v - 1)]);
        m.normals.push_back(k->vn != 0 ? normals_[static_cast<size_t>(k->vn - 1)]
                                       : smooth[static_cast<size_t>(k->v - 1)]);
      }
      m.indices.push_back(it->second);
    }
    return m;
  }
};

}  // namespace

Mesh parse_obj(const std::string& text, const std::string& path_for_messages, bool allow_nonfinite) {
  return ObjParser(text, path_for_messages, allow_nonfinite).run();
}

Mesh read_obj(const std::string& path, bool allow_nonfinite) {
  const input::FileText text = input::read_file(path, limits::kMaxObjFileBytes, "OBJ file");
  if (!text.error.empty()) throw SceneError(SourcePos{path, 0, 0}, "cannot open OBJ file: " + text.error);
  return parse_obj(text.bytes, path, allow_nonfinite);
}

}  // namespace rg1::scene
