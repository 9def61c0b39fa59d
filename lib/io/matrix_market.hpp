#pragma once
/// @file
/// Matrix Market exchange format (NIST): real matrices, coordinate (sparse) or array (dense),
/// general or symmetric; written with shortest round-trip numbers.

#include <Eigen/SparseCore>
#include <filesystem>

namespace ase {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// Reads `%%MatrixMarket matrix coordinate|array real|integer general|symmetric`.
/// Throws InputError with file, line, value found and what was expected.
SparseMatrix read_matrix_market(const std::filesystem::path& path);

/// Writes coordinate real general (symmetric when `symmetric` and the matrix is), atomically.
void write_matrix_market(const SparseMatrix& m, const std::filesystem::path& path,
                         bool symmetric = false);

}  // namespace ase
