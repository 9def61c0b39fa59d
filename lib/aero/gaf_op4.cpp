// The one place lib/aero reads Nastran OUTPUT4 files (io's reader, lib/io/op4.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "asekit/aero/gaf_table.hpp"
#include "asekit/core/error.hpp"
#include "asekit/io/op4.hpp"

namespace ase::detail {

std::vector<ComplexMatrix> read_op4_matrices(const std::filesystem::path& op4,
                                             const std::string& name) {
  std::vector<ComplexMatrix> out;
  std::vector<std::string> names;
  for (auto& m : read_op4(op4)) {
    if (m.name == name)
      out.push_back(std::move(m.values));
    else
      names.push_back(m.name);
  }
  if (out.empty()) {
    std::string found;
    for (const auto& n : names) found += (found.empty() ? "" : ", ") + n;
    throw InputError(op4.string() + ": no matrix named '" + name +
                     "' (found: " + (found.empty() ? "none" : found) + ")");
  }
  return out;
}

}  // namespace ase::detail
