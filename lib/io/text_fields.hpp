#pragma once
/// @file
/// Quoting of one text field for CSV (RFC 4180) and JSON (RFC 8259), and splitting of one CSV
/// record: the one implementation behind the result tables (io/result_table.hpp) and the study
/// tables (study/executor.hpp, study/case_table.hpp).

#include <string>
#include <vector>

namespace ase {

/// Splits one CSV line into fields (RFC 4180 quoting, "" inside quotes is one quote; no
/// embedded line breaks). Returns false on an unterminated quote. Cost: linear.
bool split_csv_line(const std::string& line, std::vector<std::string>& fields);

/// The field as written in a CSV record: quoted when it holds a comma, a quote or a line break.
std::string csv_quote(const std::string& field);

/// The text as a JSON string literal, quotes included (control characters as \u00XX).
std::string json_quote(const std::string& text);

}  // namespace ase
