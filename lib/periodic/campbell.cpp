#include "asekit/periodic/campbell.hpp"

#include <charconv>
#include <sstream>

#include "asekit/analysis/mode_tracking.hpp"
#include "asekit/core/error.hpp"
#include "asekit/periodic/fourier.hpp"
#include "asekit/periodic/mbc.hpp"
#include "asekit/periodic/mode_table.hpp"

namespace ase {
namespace {

struct PointModes {
  std::vector<ModeRow> averaged, floquet;
  SignalList states;
  double rotor_speed = 0.0;
};

// A repeated eigenvalue (the collective and differential modes of an isotropic rotor with even
// N, say) has no preferred eigenvectors: any basis of its eigenspace is returned. To track such
// modes, the basis is replaced by the projections of reference shapes (the tracks' shapes for
// the averaged modes, the averaged modes' shapes for the Floquet modes) onto the eigenspace, the
// best-represented first, orthogonalized, so that MAC and the dominant DOFs follow them.
void align_repeated_modes(std::vector<ModeRow>& modes, const SignalList& states, double rotor_speed,
                          const std::vector<ComplexVector>& track_shape) {
  std::vector<bool> done(modes.size(), false);
  for (size_t i = 0; i < modes.size(); ++i) {
    if (done[i]) continue;
    std::vector<size_t> cluster = {i};
    for (size_t j = i + 1; j < modes.size(); ++j)
      if (!done[j] && std::abs(modes[j].eigenvalue - modes[i].eigenvalue) <=
                          1e-7 * std::max(std::abs(modes[i].eigenvalue), 1e-12))
        cluster.push_back(j);
    for (size_t j : cluster) done[j] = true;
    const Eigen::Index k = static_cast<Eigen::Index>(cluster.size());
    if (k < 2 || track_shape.empty()) continue;
    ComplexMatrix V(modes[i].shape.size(), k);
    for (Eigen::Index c = 0; c < k; ++c) V.col(c) = modes[cluster[static_cast<size_t>(c)]].shape;
    const Eigen::HouseholderQR<ComplexMatrix> qr(V);
    const ComplexMatrix Q = qr.householderQ() * ComplexMatrix::Identity(V.rows(), k);
    std::vector<ComplexVector> chosen;
    std::vector<bool> used(track_shape.size(), false);
    for (Eigen::Index c = 0; c < k; ++c) {
      // The track whose shape, projected on the eigenspace less the chosen vectors, is largest
      // relative to its norm.
      double best = 0.0;
      size_t best_t = 0;
      ComplexVector best_u;
      for (size_t t = 0; t < track_shape.size(); ++t) {
        if (used[t] || track_shape[t].size() != Q.rows()) continue;
        ComplexVector u = Q * (Q.adjoint() * track_shape[t]);
        for (const auto& v : chosen) u -= v * v.dot(u);
        const double share = u.squaredNorm() / std::max(track_shape[t].squaredNorm(), 1e-300);
        if (share > best) {
          best = share;
          best_t = t;
          best_u = u;
        }
      }
      if (best < 1e-6) break;
      used[best_t] = true;
      chosen.push_back(best_u / best_u.norm());
    }
    if (static_cast<Eigen::Index>(chosen.size()) != k) continue;  // keep the solver's basis
    for (Eigen::Index c = 0; c < k; ++c) {
      ModeRow& r = modes[cluster[static_cast<size_t>(c)]];
      r.shape = chosen[static_cast<size_t>(c)];
      r.dominant_dofs = dominant_dofs(r.shape, states, 3, r.eigenvalue.imag(), rotor_speed);
    }
  }
}

PointModes analyse(const CampbellPoint& p, const CampbellOptions& o) {
  PointModes out;
  if (const auto* ss = std::get_if<StateSpace>(&p.model)) {
    const double psi = ss->operating_point().get(op::azimuth).value_or(0.0);
    const double omega = ss->operating_point().get(op::rotor_speed).value_or(0.0);
    const StateSpace m = mbc(*ss, psi, omega, o.num_blades);
    out.averaged = eigen_modes(m, "mbc-eigen");
    out.states = m.states();
    out.rotor_speed = omega;
    return out;
  }
  const auto& per = std::get<PeriodicStateSpace>(p.model);
  const PeriodicStateSpace m = mbc(per, o.num_blades);
  bool even = true;
  try {
    require_even_azimuths(m.azimuths(), p.source);
  } catch (const InputError&) {
    even = false;
  }
  out.averaged =
      eigen_modes(average(m, even ? AverageRule::fourier : AverageRule::arithmetic), "mbc-average");
  out.states = m.reference().states();
  out.rotor_speed = m.rotor_speed();
  if (o.floquet && even)
    out.floquet = floquet_modes(floquet(m, o.floquet_options), out.states, "floquet-mbc");
  return out;
}

// Orthonormal basis of the eigenspace of each mode's eigenvalue: the mode's own shape, or the
// span of all shapes of a repeated eigenvalue.
std::vector<ComplexMatrix> eigenspaces(const std::vector<ModeRow>& modes) {
  std::vector<ComplexMatrix> out;
  for (const ModeRow& a : modes) {
    std::vector<const ComplexVector*> members;
    for (const ModeRow& b : modes)
      if (std::abs(b.eigenvalue - a.eigenvalue) <= 1e-7 * std::max(std::abs(a.eigenvalue), 1e-12))
        members.push_back(&b.shape);
    ComplexMatrix V(a.shape.size(), static_cast<Eigen::Index>(members.size()));
    for (size_t c = 0; c < members.size(); ++c) V.col(static_cast<Eigen::Index>(c)) = *members[c];
    const Eigen::HouseholderQR<ComplexMatrix> qr(V);
    out.push_back(qr.householderQ() * ComplexMatrix::Identity(V.rows(), V.cols()));
  }
  return out;
}

// MAC of a vector against a subspace (orthonormal basis Q): ||Q^H v||^2 / ||v||^2.
double subspace_mac(const ComplexVector& v, const ComplexMatrix& Q) {
  const double nv = v.squaredNorm();
  if (nv == 0.0 || v.size() != Q.rows()) return 0.0;
  return (Q.adjoint() * v).squaredNorm() / nv;
}

}  // namespace

std::vector<CampbellRow> campbell(const std::vector<CampbellPoint>& points,
                                  const CampbellOptions& o) {
  std::vector<CampbellRow> rows;
  std::vector<ComplexVector> track_shape;
  SignalList first_states;
  for (size_t pi = 0; pi < points.size(); ++pi) {
    PointModes pm = analyse(points[pi], o);
    align_repeated_modes(pm.averaged, pm.states, pm.rotor_speed, track_shape);
    std::vector<ComplexVector> averaged_shapes;
    for (const ModeRow& r : pm.averaged) averaged_shapes.push_back(r.shape);
    align_repeated_modes(pm.floquet, pm.states, pm.rotor_speed, averaged_shapes);
    if (pi == 0) {
      first_states = pm.states;
    } else if (pm.states.size() != first_states.size()) {
      throw InputError("Campbell: " + points[pi].source + " has " +
                       std::to_string(pm.states.size()) + " states but " + points[0].source +
                       " has " + std::to_string(first_states.size()) +
                       "; all operating points need the same model structure");
    }
    const size_t nm = pm.averaged.size(), nt = track_shape.size();
    std::vector<int> assigned(nm, -1);
    std::vector<double> mac_of(nm, 1.0);
    std::vector<bool> low(nm, false);
    if (nt > 0) {
      const Matrix macs = mac_matrix(track_shape, averaged_shapes);
      const TrackAssignment a = assign_tracks(macs, o.min_mac);
      for (size_t m = 0; m < nm; ++m) {
        const int t = a.track_of_mode[m];
        if (t < 0) continue;
        const double best = macs(t, static_cast<Eigen::Index>(m));
        assigned[m] = t;
        mac_of[m] = best;
        double rival = 0.0;
        for (Eigen::Index k = 0; k < macs.cols(); ++k)
          if (k != static_cast<Eigen::Index>(m)) rival = std::max(rival, macs(t, k));
        low[m] = best < o.mac_threshold || rival > best - 0.1;
      }
    }
    std::vector<int> track_of(nm);
    for (size_t m = 0; m < nm; ++m) {
      if (assigned[m] < 0) {
        assigned[m] = static_cast<int>(track_shape.size());
        track_shape.push_back(pm.averaged[m].shape);
      } else {
        track_shape[static_cast<size_t>(assigned[m])] = pm.averaged[m].shape;
      }
      const ModeRow& r = pm.averaged[m];
      rows.push_back({assigned[m] + 1, static_cast<int>(pi), points[pi].value, r.method, r.freq_hz,
                      r.damping, r.eigenvalue, mac_of[m], low[m], r.dominant_dofs});
    }
    // Floquet rows: one-to-one with the averaged modes of the point, greedy by decreasing MAC
    // against the averaged mode's eigenspace (so two Floquet modes of a repeated eigenvalue land
    // on its two tracks); any left over take their best match, flagged.
    const size_t nf = pm.floquet.size();
    Matrix fm(static_cast<Eigen::Index>(nf), static_cast<Eigen::Index>(nm));
    const std::vector<ComplexMatrix> spaces = eigenspaces(pm.averaged);
    for (size_t f = 0; f < nf; ++f)
      for (size_t m = 0; m < nm; ++m)
        fm(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(m)) =
            subspace_mac(pm.floquet[f].shape, spaces[m]);
    std::vector<int> match(nf, -1);
    std::vector<double> match_mac(nf, 0.0);
    if (nm > 0 && nf > 0) {
      // Within a repeated eigenvalue the plain MAC breaks the tie (collective to collective).
      std::vector<ComplexVector> floquet_shapes;
      for (const ModeRow& r : pm.floquet) floquet_shapes.push_back(r.shape);
      const Matrix left = fm + 1e-3 * mac_matrix(floquet_shapes, averaged_shapes);
      const TrackAssignment a = assign_tracks(left);
      for (size_t f = 0; f < nf; ++f) {
        match[f] = a.mode_of_track[f];
        if (match[f] >= 0) match_mac[f] = fm(static_cast<Eigen::Index>(f), match[f]);
      }
    }
    for (size_t f = 0; f < nf; ++f) {
      bool exclusive = true;
      if (match[f] < 0 && nm > 0) {
        Eigen::Index m = 0;
        match_mac[f] = fm.row(static_cast<Eigen::Index>(f)).maxCoeff(&m);
        match[f] = static_cast<int>(m);
        exclusive = false;
      }
      const ModeRow& r = pm.floquet[f];
      const double bm = match_mac[f];
      rows.push_back({match[f] >= 0 ? assigned[static_cast<size_t>(match[f])] + 1 : 0,
                      static_cast<int>(pi), points[pi].value, r.method, r.freq_hz, r.damping,
                      r.eigenvalue, bm, !exclusive || bm < o.mac_threshold, r.dominant_dofs});
    }
  }
  return rows;
}

ResultTable campbell_table(const std::vector<CampbellRow>& rows, const std::string& parameter,
                           const std::string& parameter_unit) {
  ResultTable t("campbell", {{"track", ""},
                             {parameter, parameter_unit},
                             {"method", ""},
                             {"freq_hz", "Hz"},
                             {"damping", ""},
                             {"mac", ""},
                             {"low_confidence", ""},
                             {"dominant_dofs", ""},
                             {"real", "1/s"},
                             {"imag", "1/s"}});
  for (const auto& r : rows)
    t.add_row({static_cast<long long>(r.track), r.value, r.method, r.freq_hz, r.damping, r.mac,
               r.low_confidence, r.dominant_dofs, r.eigenvalue.real(), r.eigenvalue.imag()});
  return t;
}

}  // namespace ase
