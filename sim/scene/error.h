// SceneError: every problem found in a scene file or a mesh file it references.
#pragma once

#include <stdexcept>
#include <string>

namespace rg1::scene {

// A position in a text file. Lines and columns count from 1; a column counts characters (UTF-8
// code points, a tab is one), so it matches what an editor shows in its status bar. Line 0 means
// "the file as a whole" (it could not be opened).
struct SourcePos {
  std::string file;
  int line = 0;
  int column = 0;
};

// what() is "file:line:column: error: message", the format editors and IDEs already parse, with
// an optional second line "file:line:column: note: ..." when the error sits in a file that the
// scene references (the note points at the reference).
class SceneError : public std::runtime_error {
 public:
  SceneError(SourcePos where, const std::string& message);
  SceneError(SourcePos where, const std::string& message, SourcePos note_where,
             const std::string& note);

  const std::string& file() const { return where_.file; }
  int line() const { return where_.line; }
  int column() const { return where_.column; }
  const SourcePos& where() const { return where_; }
  const std::string& message() const { return message_; }  // without the position prefix
  bool has_note() const { return !note_.empty(); }
  const SourcePos& note_where() const { return note_where_; }
  const std::string& note() const { return note_; }

 private:
  SourcePos where_;
  std::string message_;
  SourcePos note_where_;
  std::string note_;
};

// "file:line:column" (or just "file" for line 0).
std::string format_pos(const SourcePos& p);

}  // namespace rg1::scene
