#include "sim/render/csv_writer.h"

#include <cmath>

#include <fmt/format.h>

namespace rg1::render {

std::string csv_text(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null:
      return "";
    case nlohmann::json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::number_unsigned:
      return fmt::format("{}", v.get<uint64_t>());
    case nlohmann::json::value_t::number_integer:
      return fmt::format("{}", v.get<int64_t>());
    case nlohmann::json::value_t::number_float: {
      const double d = v.get<double>();
      if (std::isnan(d)) return "nan";
      if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
      return fmt::format("{}", d);  // fmt's default is the shortest round-trip form
    }
    case nlohmann::json::value_t::string:
      return v.get<std::string>();
    default:
      return v.dump();
  }
}

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

CsvWriter& CsvWriter::field(const std::string& s) {
  if (!first_) out_ << ',';
  out_ << csv_quote(s);
  first_ = false;
  return *this;
}

void CsvWriter::end_row() {
  out_ << "\r\n";
  first_ = true;
}

}  // namespace rg1::render
