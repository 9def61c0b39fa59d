#include "periodic/campbell.hpp"

#include <charconv>
#include <sstream>

#include "core/error.hpp"
#include "periodic/table_text.hpp"
#include "periodic/fourier.hpp"
#include "periodic/mbc.hpp"
#include "periodic/mode_table.hpp"

namespace ase {
namespace {

using table_text::csv_field;
using table_text::json_string;
using table_text::number;

struct PointModes {
  std::vector<ModeRow> averaged, floquet;
  SignalList states;
};

PointModes analyse(const CampbellPoint& p, const CampbellOptions& o) {
  PointModes out;
  if (const auto* ss = std::get_if<StateSpace>(&p.model)) {
    const double psi = ss->operating_point().get(op::azimuth).value_or(0.0);
    const double omega = ss->operating_point().get(op::rotor_speed).value_or(0.0);
    const StateSpace m = mbc(*ss, psi, omega, o.num_blades);
    out.averaged = eigen_modes(m, "mbc-eigen");
    out.states = m.states();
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
  out.averaged = eigen_modes(average(m, even ? AverageRule::fourier : AverageRule::arithmetic), "mbc-average");
  out.states = m.reference().states();
  if (o.floquet && even) out.floquet = floquet_modes(floquet(m, o.floquet_options), out.states, "floquet-mbc");
  return out;
}

}  // namespace

double mac(const ComplexVector& a, const ComplexVector& b) {
  const double na = a.squaredNorm(), nb = b.squaredNorm();
  if (na == 0.0 || nb == 0.0 || a.size() != b.size()) return 0.0;
  return std::norm(a.dot(b)) / (na * nb);
}

std::vector<CampbellRow> campbell(const std::vector<CampbellPoint>& points, const CampbellOptions& o) {
  std::vector<CampbellRow> rows;
  std::vector<ComplexVector> track_shape;
  SignalList first_states;
  for (size_t pi = 0; pi < points.size(); ++pi) {
    const PointModes pm = analyse(points[pi], o);
    if (pi == 0) {
      first_states = pm.states;
    } else if (pm.states.size() != first_states.size()) {
      throw InputError("Campbell: " + points[pi].source + " has " + std::to_string(pm.states.size()) +
                       " states but " + points[0].source + " has " + std::to_string(first_states.size()) +
                       "; all operating points need the same model structure");
    }
    const size_t nm = pm.averaged.size(), nt = track_shape.size();
    std::vector<int> assigned(nm, -1);
    std::vector<double> mac_of(nm, 1.0);
    std::vector<bool> low(nm, false);
    if (nt > 0) {
      Matrix macs(static_cast<Eigen::Index>(nt), static_cast<Eigen::Index>(nm));
      for (size_t t = 0; t < nt; ++t)
        for (size_t m = 0; m < nm; ++m) macs(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(m)) = mac(track_shape[t], pm.averaged[m].shape);
      const Matrix original = macs;
      std::vector<bool> track_used(nt, false);
      for (;;) {
        Eigen::Index t = 0, m = 0;
        const double best = macs.maxCoeff(&t, &m);
        if (!(best >= o.min_mac)) break;
        assigned[static_cast<size_t>(m)] = static_cast<int>(t);
        mac_of[static_cast<size_t>(m)] = best;
        double rival = 0.0;
        for (Eigen::Index k = 0; k < original.cols(); ++k)
          if (k != m) rival = std::max(rival, original(t, k));
        low[static_cast<size_t>(m)] = best < o.mac_threshold || rival > best - 0.1;
        macs.row(t).setConstant(-1.0);
        macs.col(m).setConstant(-1.0);
        track_used[static_cast<size_t>(t)] = true;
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
      rows.push_back({assigned[m] + 1, static_cast<int>(pi), points[pi].value, r.method, r.freq_hz, r.damping,
                      r.eigenvalue, mac_of[m], low[m], r.dominant_dofs});
    }
    for (const ModeRow& f : pm.floquet) {
      size_t best = 0;
      double bm = -1.0;
      for (size_t m = 0; m < nm; ++m) {
        const double v = mac(f.shape, pm.averaged[m].shape);
        if (v > bm) {
          bm = v;
          best = m;
        }
      }
      rows.push_back({nm ? assigned[best] + 1 : 0, static_cast<int>(pi), points[pi].value, f.method, f.freq_hz,
                      f.damping, f.eigenvalue, bm, bm < o.mac_threshold, f.dominant_dofs});
    }
  }
  return rows;
}

std::string campbell_csv(const std::vector<CampbellRow>& rows, const std::string& parameter) {
  std::ostringstream o;
  o << "track," << csv_field(parameter) << ",method,freq_hz,damping,mac,low_confidence,dominant_dofs,real,imag\n";
  for (const auto& r : rows)
    o << r.track << ',' << number(r.value) << ',' << r.method << ',' << number(r.freq_hz) << ','
      << number(r.damping) << ',' << number(r.mac) << ',' << (r.low_confidence ? 1 : 0) << ','
      << csv_field(r.dominant_dofs) << ',' << number(r.eigenvalue.real()) << ','
      << number(r.eigenvalue.imag()) << '\n';
  return o.str();
}

std::string campbell_json(const std::vector<CampbellRow>& rows, const std::string& parameter) {
  std::ostringstream o;
  o << "[\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    o << "  {\"track\": " << r.track << ", " << json_string(parameter) << ": " << number(r.value)
      << ", \"method\": " << json_string(r.method) << ", \"freq_hz\": " << number(r.freq_hz)
      << ", \"damping\": " << number(r.damping) << ", \"mac\": " << number(r.mac)
      << ", \"low_confidence\": " << (r.low_confidence ? "true" : "false")
      << ", \"dominant_dofs\": " << json_string(r.dominant_dofs) << ", \"real\": " << number(r.eigenvalue.real())
      << ", \"imag\": " << number(r.eigenvalue.imag()) << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  o << "]\n";
  return o.str();
}

}  // namespace ase
