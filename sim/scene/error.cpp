#include "sim/scene/error.h"

#include <utility>

namespace rg1::scene {

std::string format_pos(const SourcePos& p) {
  if (p.line <= 0) return p.file;
  return p.file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
}

namespace {
std::string compose(const SourcePos& where, const std::string& message,
                    const SourcePos* note_where, const std::string& note) {
  std::string s = format_pos(where) + ": error: " + message;
  if (note_where != nullptr && !note.empty()) s += "\n" + format_pos(*note_where) + ": note: " + note;
  return s;
}
}  // namespace

SceneError::SceneError(SourcePos where, const std::string& message)
    : std::runtime_error(compose(where, message, nullptr, {})),
      where_(std::move(where)),
      message_(message) {}

SceneError::SceneError(SourcePos where, const std::string& message, SourcePos note_where,
                       const std::string& note)
    : std::runtime_error(compose(where, message, &note_where, note)),
      where_(std::move(where)),
      message_(message),
      note_where_(std::move(note_where)),
      note_(note) {}

}  // namespace rg1::scene
