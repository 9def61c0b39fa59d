#pragma once
/// @file
/// No half-written output files: every writer writes to a temporary file beside the target and
/// renames it into place only when writing succeeded.

#include <filesystem>
#include <functional>
#include <ostream>

namespace ase {

/// Calls `write(tmp_path)` with a temporary path in the target's folder, then renames it to
/// `target`. On any exception the temporary file is removed and the exception propagates.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

/// Text variant: `write(stream)` fills a stream opened on the temporary file.
void write_text_atomically(const std::filesystem::path& target,
                           const std::function<void(std::ostream& out)>& write);

}  // namespace ase
