// Reading and validating scene files (format: docs/scene-format.md).
#pragma once

#include <string>
#include <vector>

#include "sim/scene/error.h"
#include "sim/scene/scene.h"

namespace rg1::scene {

// Reads the file and parses it with OBJ paths relative to the file's directory. A file that
// cannot be read throws SceneError at line 0.
Scene load_scene(const std::string& path);

// `path_for_messages` names the text in errors and becomes Scene::path; relative OBJ paths are
// resolved against `base_dir` (empty: the current directory). Every error throws SceneError with
// the line and column of the offending value, key or character.
Scene parse_scene(const std::string& text, const std::string& path_for_messages,
                  const std::string& base_dir);

// The option closest to `word` when it is close enough to be a likely typo, else "" (for
// "did you mean" in messages about other files read the same way, e.g. chip configurations).
std::string suggest_name(const std::string& word, const std::vector<std::string>& options);

}  // namespace rg1::scene
