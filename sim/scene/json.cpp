#include "sim/scene/json.h"

#include "sim/input/limits.h"

#include <charconv>
#include <cstdint>
#include <map>
#include <system_error>
#include <utility>

namespace rg1::scene::json {

const Member* Node::find_member(const std::string& key) const {
  for (const Member& m : members)
    if (m.key == key) return &m;
  return nullptr;
}

const Node* Node::find(const std::string& key) const {
  const Member* m = find_member(key);
  return m != nullptr ? &m->value : nullptr;
}

std::string describe(const Node& n) {
  switch (n.type) {
    case Type::Null:
      return "null";
    case Type::Bool:
      return n.boolean ? "true" : "false";
    case Type::Number:
      return "the number " + n.text;
    case Type::String: {
      // Long strings would swamp the message; the position already says where it is.
      std::string s = n.text.size() > 40 ? n.text.substr(0, 37) + "..." : n.text;
      return "the string \"" + s + "\"";
    }
    case Type::Array:
      if (n.items.empty()) return "an empty array";
      return "an array of " + std::to_string(n.items.size()) +
             (n.items.size() == 1 ? " element" : " elements");
    case Type::Object:
      return "an object";
  }
  return "a value";
}

namespace {

// Deep enough for any sensible scene, shallow enough that the recursion cannot exhaust the stack.
constexpr int kMaxDepth = limits::kMaxJsonDepth;

class Parser {
 public:
  Parser(const std::string& text, const std::string& file) : s_(text), file_(file) {
    // Editors on Windows like to write a byte order mark; it is not part of the JSON.
    if (s_.compare(0, 3, "\xEF\xBB\xBF") == 0) i_ = 3;
  }

  Node parse_document() {
    skip_ws();
    if (at_end()) fail_here("the file is empty; expected a JSON object");
    Node root = value(0);
    skip_ws();
    if (!at_end())
      fail_here("unexpected " + what_is_here() + " after the end of the top-level value");
    return root;
  }

 private:
  const std::string& s_;
  const std::string& file_;
  size_t i_ = 0;
  int line_ = 1;
  int col_ = 1;

  bool at_end() const { return i_ >= s_.size(); }
  char peek() const { return at_end() ? '\0' : s_[i_]; }

  void advance() {
    const unsigned char c = static_cast<unsigned char>(s_[i_++]);
    if (c == '\n') {
      ++line_;
      col_ = 1;
    } else if ((c & 0xC0) != 0x80) {
      // UTF-8 continuation bytes belong to the character already counted.
      ++col_;
    }
  }

  [[noreturn]] void fail_at(int line, int col, const std::string& msg) const {
    throw SceneError(SourcePos{file_, line, col}, msg);
  }
  [[noreturn]] void fail_here(const std::string& msg) const { fail_at(line_, col_, msg); }

  std::string what_is_here() const {
    if (at_end()) return "end of file";
    const unsigned char c = static_cast<unsigned char>(peek());
    if (c < 0x20 || c >= 0x7F) {
      static const char* hex = "0123456789abcdef";
      return std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
    }
    return std::string("'") + static_cast<char>(c) + "'";
  }

  void skip_ws() {
    while (!at_end()) {
      const char c = peek();
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        advance();
      } else if (c == '/' && i_ + 1 < s_.size() && (s_[i_ + 1] == '/' || s_[i_ + 1] == '*')) {
        fail_here(
            "comments are not allowed in JSON; to annotate, add a key starting with '_', "
            "e.g. \"_comment\": \"...\"");
      } else {
        return;
      }
    }
  }

  Node value(int depth) {
    if (depth > kMaxDepth) fail_here("nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    Node n;
    n.line = line_;
    n.column = col_;
    const char c = peek();
    if (c == '{') {
      object(n, depth);
    } else if (c == '[') {
      array(n, depth);
    } else if (c == '"') {
      n.type = Type::String;
      n.text = string_literal();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      number(n);
    } else if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_') {
      word(n);
    } else if (c == '\'') {
      fail_here("JSON strings use double quotes, not single quotes");
    } else if (c == '+') {
      fail_here("JSON numbers cannot start with '+'");
    } else if (c == '.') {
      fail_here("JSON numbers need a digit before the '.', e.g. 0.5");
    } else if (at_end()) {
      fail_here("unexpected end of file; expected a value");
    } else {
      fail_here("expected a value, got " + what_is_here());
    }
    return n;
  }

  void word(Node& n) {
    const int line = line_, col = col_;
    std::string w;
    while (!at_end()) {
      const char c = peek();
      if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
        break;
      w += c;
      advance();
    }
    if (w == "true" || w == "false") {
      n.type = Type::Bool;
      n.boolean = w == "true";
    } else if (w == "null") {
      n.type = Type::Null;
    } else if (w == "NaN" || w == "nan" || w == "Infinity" || w == "inf" || w == "Inf") {
      fail_at(line, col,
              "'" + w + "' is not JSON; write non-finite numbers as the strings \"nan\", \"inf\" "
              "or \"-inf\"");
    } else if (w == "True" || w == "False" || w == "TRUE" || w == "FALSE") {
      fail_at(line, col, "'" + w + "' is not JSON; booleans are lowercase true and false");
    } else {
      fail_at(line, col, "unexpected word '" + w + "'; strings need double quotes");
    }
  }

  void object(Node& n, int depth) {
    n.type = Type::Object;
    advance();  // '{'
    skip_ws();
    if (peek() == '}') {
      advance();
      return;
    }
    std::map<std::string, std::pair<int, int>> seen;
    for (;;) {
      skip_ws();
      if (peek() != '"') {
        if (peek() == '}') fail_here("expected a key after ','; JSON does not allow a trailing comma");
        if (peek() == '\'') fail_here("JSON keys use double quotes, not single quotes");
        fail_here("expected a key in double quotes, got " + what_is_here());
      }
      Member m;
      m.line = line_;
      m.column = col_;
      m.key = string_literal();
      auto [it, fresh] = seen.emplace(m.key, std::make_pair(m.line, m.column));
      if (!fresh)
        fail_at(m.line, m.column,
                "duplicate key '" + m.key + "' (first at line " + std::to_string(it->second.first) +
                    ", column " + std::to_string(it->second.second) + ")");
      skip_ws();
      if (peek() != ':') {
        if (peek() == '=') fail_here("expected ':' after key '" + m.key + "', got '='");
        fail_here("expected ':' after key '" + m.key + "', got " + what_is_here());
      }
      advance();
      skip_ws();
      m.value = value(depth + 1);
      n.members.push_back(std::move(m));
      skip_ws();
      if (peek() == ',') {
        advance();
        continue;
      }
      if (peek() == '}') {
        advance();
        return;
      }
      if (at_end()) fail_here("unexpected end of file; expected ',' or '}' to continue the object");
      std::string msg = "expected ',' or '}' after the value of '" + n.members.back().key + "', got " +
                        what_is_here();
      if (peek() == '"') msg += "; is a ',' missing before the next key?";
      fail_here(msg);
    }
  }

  void array(Node& n, int depth) {
    n.type = Type::Array;
    advance();  // '['
    skip_ws();
    if (peek() == ']') {
      advance();
      return;
    }
    for (;;) {
      skip_ws();
      if (peek() == ']') fail_here("expected a value after ','; JSON does not allow a trailing comma");
      n.items.push_back(value(depth + 1));
      skip_ws();
      if (peek() == ',') {
        advance();
        continue;
      }
      if (peek() == ']') {
        advance();
        return;
      }
      if (at_end()) fail_here("unexpected end of file; expected ',' or ']' to continue the array");
      std::string msg = "expected ',' or ']' after an array element, got " + what_is_here();
      if (peek() == '"' || peek() == '[' || peek() == '{' || peek() == '-' || digit(peek()))
        msg += "; is a ',' missing?";
      fail_here(msg);
    }
  }

  static void append_utf8(std::string& out, uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  uint32_t hex4() {
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = peek();
      uint32_t d;
      if (c >= '0' && c <= '9') {
        d = static_cast<uint32_t>(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        d = static_cast<uint32_t>(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        d = static_cast<uint32_t>(c - 'A' + 10);
      } else {
        fail_here("expected 4 hex digits after \\u, got " + what_is_here());
      }
      v = v * 16 + d;
      advance();
    }
    return v;
  }

  // One UTF-8 encoded character (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF),
  // appended to `out`; anything else is an error, since the format says scene files are UTF-8.
  void utf8_sequence(std::string& out) {
    const auto lead = static_cast<unsigned char>(peek());
    size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (lead >= 0xC2 && lead <= 0xDF) {
      len = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      len = 3;
      if (lead == 0xE0) lo = 0xA0;  // overlong below U+0800
      if (lead == 0xED) hi = 0x9F;  // surrogates U+D800..DFFF
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      len = 4;
      if (lead == 0xF0) lo = 0x90;  // overlong below U+10000
      if (lead == 0xF4) hi = 0x8F;  // above U+10FFFF
    }
    if (len == 0) fail_here("invalid UTF-8 in a string: " + what_is_here() + " cannot start a character; scene files are UTF-8");
    for (size_t k = 1; k < len; ++k) {
      const unsigned char b = i_ + k < s_.size() ? static_cast<unsigned char>(s_[i_ + k]) : 0;
      const bool ok = k == 1 ? (b >= lo && b <= hi) : (b >= 0x80 && b <= 0xBF);
      if (!ok) fail_here("invalid UTF-8 in a string: the character starting with " + what_is_here() +
                         " is cut short or malformed; scene files are UTF-8");
    }
    for (size_t k = 0; k < len; ++k) {
      out += peek();
      advance();
    }
  }

  std::string string_literal() {
    const int line = line_, col = col_;
    advance();  // '"'
    std::string out;
    for (;;) {
      if (at_end()) fail_at(line, col, "unterminated string (it starts here)");
      const char c = peek();
      if (c == '"') {
        advance();
        return out;
      }
      if (c == '\n') fail_at(line, col, "string not closed before the end of the line");
      if (static_cast<unsigned char>(c) < 0x20)
        fail_here("control character " + what_is_here() + " in a string; write it as an escape");
      if (static_cast<unsigned char>(c) >= 0x80) {
        utf8_sequence(out);
        continue;
      }
      if (c != '\\') {
        out += c;
        advance();
        continue;
      }
      const int esc_line = line_, esc_col = col_;
      advance();
      const char e = peek();
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          advance();
          uint32_t cp = hex4();
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (peek() != '\\' || i_ + 1 >= s_.size() || s_[i_ + 1] != 'u')
              fail_at(esc_line, esc_col, "high surrogate \\u escape without its low surrogate");
            advance();
            advance();
            const uint32_t lo = hex4();
            if (lo < 0xDC00 || lo > 0xDFFF)
              fail_at(esc_line, esc_col, "high surrogate \\u escape without its low surrogate");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
            fail_at(esc_line, esc_col, "low surrogate \\u escape without a high surrogate");
          }
          append_utf8(out, cp);
          continue;  // hex4 already moved past the digits
        }
        default:
          if (at_end()) fail_at(line, col, "unterminated string (it starts here)");
          fail_at(esc_line, esc_col, "invalid escape '\\" + std::string(1, e) + "' in a string");
      }
      advance();
    }
  }

  static bool digit(char c) { return c >= '0' && c <= '9'; }

  void number(Node& n) {
    const int line = line_, col = col_;
    const size_t begin = i_;
    if (peek() == '-') advance();
    if (peek() == 'I' || peek() == 'i')
      fail_at(line, col, "'-Infinity' is not JSON; write the string \"-inf\"");
    if (!digit(peek())) fail_here("expected a digit in the number, got " + what_is_here());
    // Leading zeros would read as octal in other languages, so JSON forbids them.
    if (peek() == '0' && i_ + 1 < s_.size() && digit(s_[i_ + 1]))
      fail_at(line, col, "JSON numbers cannot have leading zeros");
    while (digit(peek())) advance();
    if (peek() == '.') {
      advance();
      if (!digit(peek())) fail_here("expected a digit after the decimal point, got " + what_is_here());
      while (digit(peek())) advance();
    }
    long long exponent = 0;
    if (peek() == 'e' || peek() == 'E') {
      advance();
      bool neg = false;
      if (peek() == '+' || peek() == '-') {
        neg = peek() == '-';
        advance();
      }
      if (!digit(peek())) fail_here("expected a digit in the exponent, got " + what_is_here());
      while (digit(peek())) {
        if (exponent < 100000) exponent = exponent * 10 + (peek() - '0');
        advance();
      }
      if (neg) exponent = -exponent;
    }
    n.type = Type::Number;
    n.text = s_.substr(begin, i_ - begin);
    const char* first = s_.data() + begin;
    const char* last = s_.data() + i_;
    const auto r = std::from_chars(first, last, n.number);
    if (r.ec == std::errc::result_out_of_range) {
      // from_chars reports both overflow and underflow to zero this way; tell them apart by the
      // decimal magnitude of the literal.
      if (decimal_magnitude(n.text, exponent) > 0)
        fail_at(line, col,
                "number " + n.text + " does not fit a double; write infinity as the string \"inf\"");
      n.number = n.text[0] == '-' ? -0.0 : 0.0;
    } else if (r.ec != std::errc() || r.ptr != last) {
      fail_at(line, col, "malformed number '" + n.text + "'");
    }
  }

  // The power of ten of the literal's leading digit.
  static long long decimal_magnitude(const std::string& t, long long exponent) {
    size_t k = t[0] == '-' ? 1 : 0;
    long long int_digits = 0;
    bool nonzero_seen = false;
    long long leading_frac_zeros = 0;
    for (; k < t.size() && digit(t[k]); ++k) {
      if (t[k] != '0') nonzero_seen = true;
      if (nonzero_seen) ++int_digits;
    }
    if (int_digits > 0) return exponent + int_digits - 1;
    if (k < t.size() && t[k] == '.') {
      for (++k; k < t.size() && t[k] == '0'; ++k) ++leading_frac_zeros;
    }
    return exponent - leading_frac_zeros - 1;
  }
};

}  // namespace

Node parse(const std::string& text, const std::string& path_for_messages) {
  Parser p(text, path_for_messages);
  return p.parse_document();
}

}  // namespace rg1::scene::json
