#include "asekit/io/mat_matrices.hpp"

#include <cctype>

#include "asekit/core/error.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/detail/mat_support.hpp"

namespace ase {

void write_mat_matrices(const std::filesystem::path& path,
                        const std::vector<std::pair<std::string, Matrix>>& variables) {
  for (const auto& [name, m] : variables) {
    bool ok =
        !name.empty() && name.size() <= 63 && std::isalpha(static_cast<unsigned char>(name[0]));
    for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!ok)
      throw InputError(path.string() + ": '" + name +
                       "' is not a MATLAB variable name (letter, then letters, digits, _)");
    if (!m.allFinite())
      throw InputError(path.string() + ": variable '" + name + "' has a non-finite entry");
  }
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    detail::silence_matio();
    mat_t* mat = Mat_CreateVer(tmp.string().c_str(), nullptr, MAT_FT_MAT5);
    if (!mat)
      throw InputError(path.string() + ": cannot create .mat file (" + detail::matio_message() +
                       ")");
    try {
      for (const auto& [name, m] : variables) {
        size_t dims[2] = {static_cast<size_t>(m.rows()), static_cast<size_t>(m.cols())};
        detail::Var v(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                        m.size() ? const_cast<double*>(m.data()) : nullptr, 0));
        if (!v || Mat_VarWrite(mat, v.get(), MAT_COMPRESSION_NONE) != 0)
          throw InputError(path.string() + ": cannot write variable '" + name + "' (" +
                           detail::matio_message() + ")");
      }
    } catch (...) {
      Mat_Close(mat);
      throw;
    }
    if (Mat_Close(mat) != 0)
      throw InputError(path.string() + ": cannot finish writing (" + detail::matio_message() +
                       ")");
    detail::verify_written_mat(tmp.string(), path.string(), variables.size());
  });
}

}  // namespace ase
