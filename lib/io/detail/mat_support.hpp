#pragma once
/// @file
/// Internal helpers shared by the .mat reader and writer (mat_file.cpp, mat_read.cpp): matio
/// ownership, silenced logging, and the UTF-8 <-> UTF-16 text of .mat char arrays.

#include <matio.h>

#include <memory>
#include <string>

namespace ase::detail {

/// The last message matio logged on this thread (matio prints by default; the library never
/// prints, so messages go into exception texts instead).
std::string& matio_message();
/// Installs the silent logger once per process.
void silence_matio();

struct VarDeleter {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarDeleter>;

/// Walks a level-5 MAT file's uncompressed elements and checks each tag against the bytes
/// present and each dimension against core/limits.hpp, so that matio never reads past a buffer
/// or allocates what a tag claims (mat_check.cpp). Files that are not level 5 are left to matio.
/// Cost: reads the file once. @throws InputError naming the file and the byte offset, LimitError.
void check_mat_structure(const std::string& path);

/// matio does not report failed writes (a full disk, a file size limit): after Mat_Close the
/// written file is walked again and must hold exactly `variables` complete variables.
/// @throws InputError "<target>: cannot write (the written file is incomplete: disk full?)".
void verify_written_mat(const std::string& tmp, const std::string& target, size_t variables);

/// .mat char arrays hold UTF-16 code units; asekit strings are UTF-8.
std::u16string utf8_to_utf16(const std::string& s);

}  // namespace ase::detail
