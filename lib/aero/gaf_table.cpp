#include "asekit/aero/gaf_table.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "asekit/aero/detail/table_interpolation.hpp"
#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {
namespace {

void fill_names(std::vector<std::string>& names, int count, const std::string& prefix) {
  if (names.empty())
    for (int i = 0; i < count; ++i) names.push_back(prefix + std::to_string(i + 1));
}

int cols_of(const std::vector<ComplexMatrix>& v) {
  return v.empty() ? 0 : static_cast<int>(v.front().cols());
}

}  // namespace

GafInterpolation gaf_interpolation_from_string(const std::string& s) {
  if (s == "linear") return GafInterpolation::linear;
  if (s == "spline") return GafInterpolation::spline;
  throw InputError("interpolation: found '" + s + "', expected linear or spline");
}

std::string to_string(GafInterpolation m) {
  return m == GafInterpolation::linear ? "linear" : "spline";
}

ComplexMatrix GafTable::all_columns(int i) const {
  const auto n = static_cast<std::size_t>(i);
  ComplexMatrix q(num_modes(), num_columns());
  q.leftCols(num_modes()) = qhh[n];
  if (num_controls() > 0) q.middleCols(num_modes(), num_controls()) = qhc[n];
  if (num_gusts() > 0) q.rightCols(num_gusts()) = qhg[n];
  return q;
}

void GafTable::validate(const std::string& where) {
  const std::string at = where + ": ";
  if (k.empty()) throw InputError(at + "no reduced frequencies");
  if (qhh.size() != k.size())
    throw InputError(at + "found " + std::to_string(qhh.size()) + " Q_hh matrices for " +
                     std::to_string(k.size()) + " reduced frequencies; expected one per k");
  if (!(reference_length > 0.0) || !std::isfinite(reference_length))
    throw InputError(at + "reference length " + format_double(reference_length) +
                     ", expected a positive length");
  if (!std::isfinite(mach) || mach < 0.0)
    throw InputError(at + "Mach " + format_double(mach) + ", expected >= 0");
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (!std::isfinite(k[i]) || k[i] < 0.0)
      throw InputError(at + "k = " + format_double(k[i]) + ", expected a finite k >= 0");
    if (i > 0 && !(k[i] > k[i - 1]))
      throw InputError(at + "k list not strictly increasing at k = " + format_double(k[i]) +
                       " after " + format_double(k[i - 1]));
  }
  const int nm = static_cast<int>(qhh.front().rows());
  if (qhh.front().cols() != nm)
    throw InputError(at + "Q_hh is " + std::to_string(nm) + " x " +
                     std::to_string(qhh.front().cols()) +
                     ", expected a square modes x modes matrix");
  if (qhc.empty()) qhc.assign(k.size(), ComplexMatrix(nm, 0));
  if (qhg.empty()) qhg.assign(k.size(), ComplexMatrix(nm, 0));
  if (qhc.size() != k.size() || qhg.size() != k.size())
    throw InputError(at + "Q_hc or Q_hg has a matrix count different from the k count " +
                     std::to_string(k.size()));
  const int nc = cols_of(qhc), ng = cols_of(qhg);
  for (std::size_t i = 0; i < k.size(); ++i) {
    const std::string ki = " at k = " + format_double(k[i]);
    if (qhh[i].rows() != nm || qhh[i].cols() != nm)
      throw InputError(at + "Q_hh" + ki + " is " + std::to_string(qhh[i].rows()) + " x " +
                       std::to_string(qhh[i].cols()) + ", expected " + std::to_string(nm) + " x " +
                       std::to_string(nm));
    if (qhc[i].rows() != nm || qhc[i].cols() != nc)
      throw InputError(at + "Q_hc" + ki + " has the wrong size, expected " + std::to_string(nm) +
                       " x " + std::to_string(nc));
    if (qhg[i].rows() != nm || qhg[i].cols() != ng)
      throw InputError(at + "Q_hg" + ki + " has the wrong size, expected " + std::to_string(nm) +
                       " x " + std::to_string(ng));
    if (!qhh[i].allFinite() || !qhc[i].allFinite() || !qhg[i].allFinite())
      throw InputError(at + "non-finite GAF entry" + ki);
  }
  fill_names(mode_names, nm, "mode");
  fill_names(control_names, nc, "control");
  fill_names(gust_names, ng, "gust");
  auto check_count = [&](const std::vector<std::string>& names, int n, const char* what) {
    if (static_cast<int>(names.size()) != n)
      throw InputError(at + std::to_string(names.size()) + " " + what + " names for " +
                       std::to_string(n) + " " + what + "s");
  };
  check_count(mode_names, nm, "mode");
  check_count(control_names, nc, "control");
  check_count(gust_names, ng, "gust");
  std::set<std::string> seen;
  for (const auto* list : {&mode_names, &control_names, &gust_names})
    for (const auto& n : *list)
      if (!seen.insert(n).second) throw InputError(at + "duplicate column name '" + n + "'");
}

ComplexMatrix GafTable::interpolate(double kk, GafInterpolation method) const {
  if (!(kk >= k.front() - 1e-12 * std::max(1.0, k.front())) || !(kk <= k.back() * (1.0 + 1e-12)))
    throw InputError("GAF table (Mach " + format_double(mach) + "): k = " + format_double(kk) +
                     " outside the tabulated range [" + format_double(k.front()) + ", " +
                     format_double(k.back()) + "]; GAFs are not extrapolated");
  std::vector<ComplexMatrix> ys;
  ys.reserve(k.size());
  for (int i = 0; i < num_k(); ++i) ys.push_back(all_columns(i));
  return detail::interpolate_matrices(k, ys, std::clamp(kk, k.front(), k.back()), method);
}

void GafSet::validate(const std::string& where) {
  if (tables.empty()) throw InputError(where + ": no GAF tables");
  std::sort(tables.begin(), tables.end(),
            [](const GafTable& a, const GafTable& b) { return a.mach < b.mach; });
  for (std::size_t i = 0; i < tables.size(); ++i) {
    auto& t = tables[i];
    t.validate(where + " (Mach " + format_double(t.mach) + ")");
    if (i == 0) continue;
    const auto& f = tables.front();
    const std::string at = where + ": table at Mach " + format_double(t.mach);
    if (t.mach == tables[i - 1].mach) throw InputError(at + " appears twice");
    if (t.k != f.k)
      throw InputError(at + " has a k list different from Mach " + format_double(f.mach));
    if (t.mode_names != f.mode_names || t.control_names != f.control_names ||
        t.gust_names != f.gust_names)
      throw InputError(at + " has different mode, control or gust columns");
    if (t.semichord() != f.semichord()) throw InputError(at + " has a different reference length");
  }
}

GafTable GafSet::at_mach(double mach, GafInterpolation method) const {
  const double lo = min_mach(), hi = max_mach();
  for (const auto& t : tables)
    if (std::abs(t.mach - mach) <= 1e-12) return t;
  if (!(mach >= lo && mach <= hi))
    throw InputError("Mach " + format_double(mach) + " outside the GAF table range [" +
                     format_double(lo) + ", " + format_double(hi) +
                     "]; GAFs are not extrapolated in Mach");
  GafTable out = tables.front();
  out.mach = mach;
  out.source += " (interpolated in Mach, " + to_string(method) + ")";
  std::vector<double> machs;
  for (const auto& t : tables) machs.push_back(t.mach);
  auto blend = [&](auto member) {
    for (std::size_t i = 0; i < out.k.size(); ++i) {
      std::vector<ComplexMatrix> ys;
      for (const auto& t : tables) ys.push_back((t.*member)[i]);
      (out.*member)[i] = detail::interpolate_matrices(machs, ys, mach, method);
    }
  };
  blend(&GafTable::qhh);
  blend(&GafTable::qhc);
  blend(&GafTable::qhg);
  return out;
}

}  // namespace ase
