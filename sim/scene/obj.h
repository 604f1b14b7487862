// A Wavefront OBJ reader for triangle meshes.
//
// Reads v, vn and f (v, v/vt, v//vn, v/vt/vn; negative indices count back from the last vertex
// defined so far); polygons are fan-triangulated from their first corner. vt, o, g, s, usemtl and
// mtllib are read past (the chip has no textures or material libraries); any other statement is
// an error rather than being dropped silently. Corners are de-indexed by their (v, vn) pair, so
// the Mesh has one normal per vertex; corners without vn get the smooth area-weighted normal of
// their position (compute_smooth_normals).
#pragma once

#include <string>

#include "sim/scene/error.h"
#include "sim/scene/scene.h"

namespace rg1::scene {

// Errors throw SceneError at the OBJ line and column. Non-finite coordinates ("nan", "inf") are
// errors unless allow_nonfinite. The Mesh's name is path_for_messages. A file without faces gives
// an empty mesh; the caller decides whether that is an error.
Mesh parse_obj(const std::string& text, const std::string& path_for_messages,
               bool allow_nonfinite = false);

// Reads the file; if it cannot be opened, throws SceneError at line 0 (the whole file).
Mesh read_obj(const std::string& path, bool allow_nonfinite = false);

}  // namespace rg1::scene
