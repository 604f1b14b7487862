// A small JSON reader that remembers where every value came from.
//
// The scene loader needs the line and column of every value, not only of syntax errors, so that
// a wrong type or a bad value points at the spot in the file; nlohmann-json as packaged in Debian
// reports positions for syntax errors only. The grammar is strict RFC 8259 (no comments, no
// trailing commas); the errors say which JSON habit was broken.
#pragma once

#include <string>
#include <vector>

#include "sim/scene/error.h"

namespace rg1::scene::json {

enum class Type { Null, Bool, Number, String, Array, Object };

struct Member;

struct Node {
  Type type = Type::Null;
  int line = 0;    // where the value's first character is
  int column = 0;
  bool boolean = false;
  double number = 0.0;
  std::string text;             // String: the decoded value; Number: the literal as written
  std::vector<Node> items;      // Array
  std::vector<Member> members;  // Object, in file order; keys are unique

  const Node* find(const std::string& key) const;  // nullptr when absent
  const Member* find_member(const std::string& key) const;
};

struct Member {
  std::string key;
  int line = 0;  // where the key's opening quote is
  int column = 0;
  Node value;
};

// Throws SceneError (with file = path_for_messages) on a syntax error, a duplicate key, nesting
// deeper than 200 levels or a number that does not fit a double.
Node parse(const std::string& text, const std::string& path_for_messages);

// "an object", "the string \"red\"", "the number 1.5", ... for "expected X, got Y" messages.
std::string describe(const Node& n);

}  // namespace rg1::scene::json
