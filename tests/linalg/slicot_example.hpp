#pragma once
// Reader for SLICOT example files (../shared/data/slicot/*.dat, *.res): a heading line, then
// free-format Fortran list input (mode characters and numbers; matrices row by row).

#include <Eigen/Dense>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ase::test {

struct TokenStream {
  std::vector<std::string> tokens;
  std::size_t pos = 0;
  std::string next() { return pos < tokens.size() ? tokens[pos++] : std::string(); }
  double number() { return std::stod(next()); }
  /// n x m matrix read row by row (Fortran ((A(I,J), J=1,M), I=1,N)).
  Eigen::MatrixXd matrix(int n, int m) {
    Eigen::MatrixXd a(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) a(i, j) = number();
    return a;
  }
};

/// Tokens of a .dat file after its heading line.
inline TokenStream read_slicot_dat(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  TokenStream ts;
  std::string tok;
  while (in >> tok) ts.tokens.push_back(tok);
  return ts;
}

/// Numbers of a .res file that follow the line containing `marker`, on the following lines
/// until a blank line.
inline std::vector<double> read_slicot_res_block(const std::filesystem::path& p,
                                                 const std::string& marker) {
  std::ifstream in(p);
  std::string line;
  std::vector<double> out;
  bool on = false;
  while (std::getline(in, line)) {
    if (!on) {
      if (line.find(marker) != std::string::npos) {
        on = true;
        // numbers after '=' on the marker line itself (scalars such as "RCOND = 0.31")
        auto eq = line.find('=');
        if (eq != std::string::npos) {
          std::istringstream s(line.substr(eq + 1));
          double v;
          while (s >> v) out.push_back(v);
          if (!out.empty()) return out;
        }
      }
      continue;
    }
    std::istringstream s(line);
    double v;
    bool any = false;
    while (s >> v) {
      out.push_back(v);
      any = true;
    }
    if (!any && !out.empty()) break;
  }
  return out;
}

}  // namespace ase::test
