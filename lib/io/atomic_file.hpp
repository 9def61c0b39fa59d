#pragma once
/// @file
/// No half-written output files: every writer writes to a temporary file beside the target and
/// renames it into place only when writing succeeded.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace ase {

/// Calls `write(tmp_path)` with a temporary path in the target's folder, then renames it to
/// `target`. On any exception the temporary file is removed and the exception propagates, so
/// the previous target (if any) is intact and no partial file is left. While an
/// OutputTransaction is open the complete temporary file is staged in it instead, and renamed
/// when the transaction commits.
/// @throws InputError "<target>: cannot write (<reason>)" for a folder that is not writable, a
/// full disk or a file size limit, "<target>: folder '<dir>' does not exist".
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

/// All or nothing for the several files of one command (a main file and its sidecars, the
/// per-matrix CSV files of a model, a model and a mode table): while a transaction is open,
/// every write_atomically() of the process (any thread) writes, flushes and checks its
/// temporary file as usual but stages it; commit() renames all of them into place; a
/// transaction destroyed without commit() (an exception on the way) removes every staged
/// temporary, so a command that fails leaves no new file and every previous file intact.
/// Transactions nest: an inner one joins the outermost (its commit() is a no-op), so a writer
/// of several files (write_result() with CSV sidecars) is all or nothing on its own and inside
/// a tool (tool::run opens one around every tool's body). A target staged twice keeps the last
/// content. Not thread-safe to open or commit from several threads at once.
class OutputTransaction {
 public:
  OutputTransaction();
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  /// Renames every staged file to its target (outermost transaction only). A rename that fails
  /// (practically only a target that became a folder) throws InputError "<target>: cannot
  /// write (...)" after removing the temporaries not yet renamed; files renamed before it stay.
  void commit();

 private:
  bool outermost_;
  bool committed_ = false;
};

/// Removes every temporary file a write_atomically() of this process has open (the targets are
/// untouched). Async-signal-safe: the tools call it from their SIGINT/SIGTERM handler.
void remove_pending_outputs() noexcept;

/// Text variant: `write(stream)` fills a stream opened on the temporary file.
void write_text_atomically(const std::filesystem::path& target,
                           const std::function<void(std::ostream& out)>& write);

}  // namespace ase
