// CSV as RFC 4180 writes it, for tables other programs read back (pandas, Python's csv, a
// spreadsheet): fields holding a comma, a quote, CR or LF are quoted with inner quotes doubled,
// records end in CRLF. Numbers keep their type: integers are written exactly (a 64-bit cycle
// count never becomes 4.29712e+06), doubles as the shortest text that reads back to the same
// double, booleans as true/false, null as an empty field.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

namespace rg1::render {

// The text of one field before quoting: "" for null, "true"/"false", exact integers, shortest
// round-trip doubles (NaN and infinities as nan, inf, -inf, which Python's float() reads).
// Objects and arrays are written as compact JSON.
std::string csv_text(const nlohmann::json& v);

// s, quoted when RFC 4180 requires it.
std::string csv_quote(const std::string& s);

class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& out) : out_(out) {}
  CsvWriter& field(const std::string& s);
  CsvWriter& field(const char* s) { return field(std::string(s)); }
  CsvWriter& field(const nlohmann::json& v) { return field(csv_text(v)); }
  void end_row();

 private:
  std::ostream& out_;
  bool first_ = true;
};

}  // namespace rg1::render
