#pragma once
/// @file
/// Writes result documents (core/result_table.hpp) as an aligned text table, CSV or JSON, to a
/// stream or atomically to files: the one output module of every tool (docs/tools.md).

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string_view>

#include "asekit/core/result_table.hpp"

namespace ase {

enum class OutputFormat { text, csv, json };

/// The format a tool writes: `format` when given ("table" or "text", "csv", "json"), else from
/// the extension of `output` (.csv, .json, anything else text), else `fallback`.
/// @throws InputError "--format: found 'X', expected one of table, csv, json".
OutputFormat resolve_output_format(std::string_view format, const std::filesystem::path& output,
                                   OutputFormat fallback);

/// Writes the document to `out` in the given format (CSV: every table, as on stdout).
/// @throws InputError for an infinite number (the message names the table, column and row).
void write_result(std::ostream& out, const ResultDocument& doc, OutputFormat format);

/// Writes the document to `output` atomically (io/atomic_file.hpp), a CSV document with several
/// tables to one file per table (see above), all or nothing (an OutputTransaction: a file
/// that cannot be written leaves none of them new); with an empty `output`, to `stdout_stream`.
/// Cost: linear in the cells. @throws InputError as write_result and write_atomically.
void write_result(const std::filesystem::path& output, const ResultDocument& doc,
                  OutputFormat format, std::ostream& stdout_stream);

/// The file a CSV document's table `index` goes to when the document is written to `output`:
/// `output` itself for the first table, `STEM.NAME.csv` beside it for the others.
std::filesystem::path csv_table_path(const std::filesystem::path& output, const ResultDocument& doc,
                                     std::size_t index);

}  // namespace ase
