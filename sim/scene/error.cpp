#include "sim/scene/error.h"

#include <utility>

namespace rg1::scene {

std::string format_pos(const SourcePos& p) {
  if (p.line <= 0) return p.file;
  return p.file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
}

namespace {

// Messages quote what the file said (keys, words, OBJ statements). A control character, NUL
// above all, would cut the message short where it is printed as a C string, or garble the
// terminal, so each one is shown as a JSON-style escape instead.
std::string printable(const std::string& text) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7F) {
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

std::string compose(const SourcePos& where, const std::string& message,
                    const SourcePos* note_where, const std::string& note) {
  std::string s = format_pos(where) + ": error: " + message;
  if (note_where != nullptr && !note.empty()) s += "\n" + format_pos(*note_where) + ": note: " + printable(note);
  return s;
}
}  // namespace

SceneError::SceneError(SourcePos where, const std::string& message)
    : std::runtime_error(compose(where, printable(message), nullptr, {})),
      where_(std::move(where)),
      message_(printable(message)) {}

SceneError::SceneError(SourcePos where, const std::string& message, SourcePos note_where,
                       const std::string& note)
    : std::runtime_error(compose(where, printable(message), &note_where, note)),
      where_(std::move(where)),
      message_(printable(message)),
      note_where_(std::move(note_where)),
      note_(printable(note)) {}

}  // namespace rg1::scene
