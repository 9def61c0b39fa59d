#pragma once
/// @file
/// Text fields of the CSV and JSON tables written by lib/periodic (mode and Campbell tables):
/// shortest round-trip numbers, quoted CSV fields, escaped JSON strings.

#include <charconv>
#include <string>

namespace ase::table_text {

inline std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

inline std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// Quotes and escapes `"` and `\`; control characters become spaces.
inline std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace ase::table_text
