#include "asekit/control/controller_element.hpp"

#include "asekit/core/error.hpp"

#include <limits>

namespace ase {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

struct KindName {
  ElementKind kind;
  const char* name;
};
constexpr KindName kinds[] = {{ElementKind::gain, "gain"},
                              {ElementKind::lead_lag, "lead_lag"},
                              {ElementKind::washout, "washout"},
                              {ElementKind::first_order, "first_order"},
                              {ElementKind::notch, "notch"},
                              {ElementKind::second_order, "second_order"},
                              {ElementKind::state_space, "state_space"}};

int fixed_states(ElementKind k) {
  switch (k) {
    case ElementKind::gain:
      return 0;
    case ElementKind::lead_lag:
    case ElementKind::washout:
    case ElementKind::first_order:
      return 1;
    case ElementKind::notch:
    case ElementKind::second_order:
      return 2;
    case ElementKind::state_space:
      break;
  }
  return -1;
}

Realization zeros(int n, int m, int l) {
  return {Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, m), Eigen::MatrixXd::Zero(l, n),
          Eigen::MatrixXd::Zero(l, m)};
}

// Companion form of s^2 + 2 zeta omega s + omega^2.
void companion(Realization& r, double omega, double zeta) {
  r.A << 0, 1, -omega * omega, -2 * zeta * omega;
  r.B << 0, 1;
}

}  // namespace

ElementKind element_kind_from_string(const std::string& text) {
  for (const auto& k : kinds)
    if (text == k.name) return k.kind;
  throw InputError("controller element kind '" + text +
                   "': expected gain, lead_lag, washout, first_order, notch, second_order or "
                   "state_space");
}

const char* to_string(ElementKind k) {
  for (const auto& e : kinds)
    if (e.kind == k) return e.name;
  return "?";
}

std::vector<std::string> element_parameter_names(ElementKind k) {
  switch (k) {
    case ElementKind::gain:
      return {"k"};
    case ElementKind::lead_lag:
      return {"k", "T1", "T2"};
    case ElementKind::washout:
    case ElementKind::first_order:
      return {"k", "tau"};
    case ElementKind::notch:
      return {"omega", "zeta_z", "zeta_p"};
    case ElementKind::second_order:
      return {"k", "omega", "zeta"};
    case ElementKind::state_space:
      break;
  }
  return {};
}

ControllerElement ControllerElement::siso(const std::string& name, ElementKind kind, int input,
                                          int output, const Eigen::VectorXd& theta) {
  ControllerElement e;
  e.name = name;
  e.kind = kind;
  e.inputs = {input};
  e.outputs = {output};
  e.states = fixed_states(kind);
  e.theta = theta;
  e.free.assign(static_cast<std::size_t>(theta.size()), true);
  e.lower = Eigen::VectorXd::Constant(theta.size(), -inf);
  e.upper = Eigen::VectorXd::Constant(theta.size(), inf);
  // Time constants and frequencies must stay positive for the forms to be what they say.
  const auto names = element_parameter_names(kind);
  for (std::size_t j = 0; j < names.size() && j < static_cast<std::size_t>(theta.size()); ++j)
    if (names[j] == "T1" || names[j] == "T2" || names[j] == "tau" || names[j] == "omega")
      e.lower(static_cast<Eigen::Index>(j)) = 0;
  return e;
}

ControllerElement ControllerElement::state_space(const std::string& name,
                                                 const std::vector<int>& inputs,
                                                 const std::vector<int>& outputs,
                                                 const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                 const Eigen::MatrixXd& C,
                                                 const Eigen::MatrixXd& D) {
  ControllerElement e;
  e.name = name;
  e.kind = ElementKind::state_space;
  e.inputs = inputs;
  e.outputs = outputs;
  e.states = static_cast<int>(A.rows());
  e.theta.resize(A.size() + B.size() + C.size() + D.size());
  e.theta << A.reshaped(), B.reshaped(), C.reshaped(), D.reshaped();
  e.free.assign(static_cast<std::size_t>(e.theta.size()), true);
  e.lower = Eigen::VectorXd::Constant(e.theta.size(), -inf);
  e.upper = Eigen::VectorXd::Constant(e.theta.size(), inf);
  return e;
}

void ControllerElement::check(int ny, int nu) const {
  const std::string where = "controller element '" + name + "' (" + to_string(kind) + ")";
  const auto n = static_cast<Eigen::Index>(states), m = static_cast<Eigen::Index>(inputs.size()),
             l = static_cast<Eigen::Index>(outputs.size());
  const Eigen::Index expected =
      kind == ElementKind::state_space
          ? n * n + n * m + l * n + l * m
          : static_cast<Eigen::Index>(element_parameter_names(kind).size());
  if (theta.size() != expected)
    throw InputError(where + ": " + std::to_string(theta.size()) + " parameters, expected " +
                     std::to_string(expected));
  if (kind != ElementKind::state_space && (m != 1 || l != 1 || states != fixed_states(kind)))
    throw InputError(where + ": expected one input, one output and " +
                     std::to_string(fixed_states(kind)) + " states");
  if (m == 0 || l == 0) throw InputError(where + ": needs at least one input and one output");
  for (int i : inputs)
    if (i < 0 || i >= ny) throw InputError(where + ": input index " + std::to_string(i));
  for (int o : outputs)
    if (o < 0 || o >= nu) throw InputError(where + ": output index " + std::to_string(o));
  if (static_cast<Eigen::Index>(free.size()) != theta.size() || lower.size() != theta.size() ||
      upper.size() != theta.size())
    throw InputError(where + ": mask or bounds differ in size from the parameters");
  for (Eigen::Index j = 0; j < theta.size(); ++j)
    if (lower(j) > upper(j))
      throw InputError(where + ": parameter " + std::to_string(j) + " has lower bound " +
                       std::to_string(lower(j)) + " > upper " + std::to_string(upper(j)));
}

Realization ControllerElement::realize(const Eigen::VectorXd& t) const {
  const int n = states, m = static_cast<int>(inputs.size()), l = static_cast<int>(outputs.size());
  Realization r = zeros(n, m, l);
  switch (kind) {
    case ElementKind::gain:
      r.D(0, 0) = t(0);
      break;
    case ElementKind::lead_lag:  // k T1/T2 + k (T2 - T1)/T2^2 / (s + 1/T2)
      r.A(0, 0) = -1 / t(2);
      r.B(0, 0) = 1;
      r.C(0, 0) = t(0) * (t(2) - t(1)) / (t(2) * t(2));
      r.D(0, 0) = t(0) * t(1) / t(2);
      break;
    case ElementKind::washout:  // k - (k/tau) / (s + 1/tau)
      r.A(0, 0) = -1 / t(1);
      r.B(0, 0) = 1;
      r.C(0, 0) = -t(0) / t(1);
      r.D(0, 0) = t(0);
      break;
    case ElementKind::first_order:  // (k/tau) / (s + 1/tau)
      r.A(0, 0) = -1 / t(1);
      r.B(0, 0) = 1;
      r.C(0, 0) = t(0) / t(1);
      break;
    case ElementKind::notch:  // 1 + 2 (zeta_z - zeta_p) omega s / den
      companion(r, t(0), t(2));
      r.C(0, 1) = 2 * (t(1) - t(2)) * t(0);
      r.D(0, 0) = 1;
      break;
    case ElementKind::second_order:
      companion(r, t(1), t(2));
      r.C(0, 0) = t(0) * t(1) * t(1);
      break;
    case ElementKind::state_space: {
      Eigen::Index o = 0;
      r.A = t.segment(o, n * n).reshaped(n, n);
      o += n * n;
      r.B = t.segment(o, n * m).reshaped(n, m);
      o += n * m;
      r.C = t.segment(o, l * n).reshaped(l, n);
      o += l * n;
      r.D = t.segment(o, l * m).reshaped(l, m);
      break;
    }
  }
  return r;
}

std::vector<Realization> ControllerElement::derivatives(const Eigen::VectorXd& t) const {
  const int n = states, m = static_cast<int>(inputs.size()), l = static_cast<int>(outputs.size());
  std::vector<Realization> d(static_cast<std::size_t>(t.size()), zeros(n, m, l));
  switch (kind) {
    case ElementKind::gain:
      d[0].D(0, 0) = 1;
      break;
    case ElementKind::lead_lag: {
      const double k = t(0), T1 = t(1), T2 = t(2);
      d[0].C(0, 0) = (T2 - T1) / (T2 * T2);
      d[0].D(0, 0) = T1 / T2;
      d[1].C(0, 0) = -k / (T2 * T2);
      d[1].D(0, 0) = k / T2;
      d[2].A(0, 0) = 1 / (T2 * T2);
      d[2].C(0, 0) = k * (2 * T1 - T2) / (T2 * T2 * T2);
      d[2].D(0, 0) = -k * T1 / (T2 * T2);
      break;
    }
    case ElementKind::washout: {
      const double k = t(0), tau = t(1);
      d[0].C(0, 0) = -1 / tau;
      d[0].D(0, 0) = 1;
      d[1].A(0, 0) = 1 / (tau * tau);
      d[1].C(0, 0) = k / (tau * tau);
      break;
    }
    case ElementKind::first_order: {
      const double k = t(0), tau = t(1);
      d[0].C(0, 0) = 1 / tau;
      d[1].A(0, 0) = 1 / (tau * tau);
      d[1].C(0, 0) = -k / (tau * tau);
      break;
    }
    case ElementKind::notch: {
      const double w = t(0), zz = t(1), zp = t(2);
      d[0].A(1, 0) = -2 * w;
      d[0].A(1, 1) = -2 * zp;
      d[0].C(0, 1) = 2 * (zz - zp);
      d[1].C(0, 1) = 2 * w;
      d[2].A(1, 1) = -2 * w;
      d[2].C(0, 1) = -2 * w;
      break;
    }
    case ElementKind::second_order: {
      const double k = t(0), w = t(1), z = t(2);
      d[0].C(0, 0) = w * w;
      d[1].A(1, 0) = -2 * w;
      d[1].A(1, 1) = -2 * z;
      d[1].C(0, 0) = 2 * k * w;
      d[2].A(1, 1) = -2 * w;
      break;
    }
    case ElementKind::state_space: {
      // Linear in theta: derivative j is the unit matrix of entry j.
      for (Eigen::Index j = 0; j < t.size(); ++j) {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(t.size());
        e(j) = 1;
        d[static_cast<std::size_t>(j)] = realize(e);
      }
      break;
    }
  }
  return d;
}

// ---------------------------------------------------------------------------------------------

namespace {

// Adds element e's realization r into K_a at state offset o.
void place(const ControllerElement& e, const Realization& r, Eigen::Index nu, Eigen::Index ny,
           Eigen::Index o, Eigen::MatrixXd& Ka) {
  const Eigen::Index n = e.states;
  Ka.block(nu + o, ny + o, n, n) += r.A;
  for (std::size_t c = 0; c < e.inputs.size(); ++c) {
    const auto cc = static_cast<Eigen::Index>(c);
    Ka.block(nu + o, e.inputs[c], n, 1) += r.B.col(cc);
    for (std::size_t q = 0; q < e.outputs.size(); ++q)
      Ka(e.outputs[q], e.inputs[c]) += r.D(static_cast<Eigen::Index>(q), cc);
  }
  for (std::size_t q = 0; q < e.outputs.size(); ++q)
    Ka.block(e.outputs[q], ny + o, 1, n) += r.C.row(static_cast<Eigen::Index>(q));
}

// Inner product <G, place(r)> without forming the placed matrix.
double contract(const ControllerElement& e, const Realization& r, Eigen::Index nu, Eigen::Index ny,
                Eigen::Index o, const Eigen::MatrixXd& G) {
  const Eigen::Index n = e.states;
  double s = G.block(nu + o, ny + o, n, n).cwiseProduct(r.A).sum();
  for (std::size_t c = 0; c < e.inputs.size(); ++c) {
    const auto cc = static_cast<Eigen::Index>(c);
    s += G.block(nu + o, e.inputs[c], n, 1).cwiseProduct(r.B.col(cc)).sum();
    for (std::size_t q = 0; q < e.outputs.size(); ++q)
      s += G(e.outputs[q], e.inputs[c]) * r.D(static_cast<Eigen::Index>(q), cc);
  }
  for (std::size_t q = 0; q < e.outputs.size(); ++q)
    s += G.block(e.outputs[q], ny + o, 1, n)
             .cwiseProduct(r.C.row(static_cast<Eigen::Index>(q)))
             .sum();
  return s;
}

// theta of element e with its free entries taken from p starting at k (k advanced).
Eigen::VectorXd element_theta(const ControllerElement& e, const Eigen::VectorXd& p,
                              Eigen::Index& k) {
  Eigen::VectorXd t = e.theta;
  for (Eigen::Index j = 0; j < t.size(); ++j)
    if (e.free[static_cast<std::size_t>(j)]) t(j) = p(k++);
  return t;
}

Eigen::VectorXd collect(const ControllerStructure& s, const Eigen::VectorXd& head,
                        const Eigen::VectorXd ControllerElement::*field) {
  Eigen::VectorXd p(s.parameter_count());
  Eigen::Index k = head.size();
  p.head(k) = head;
  for (const auto& e : s.elements)
    for (Eigen::Index j = 0; j < e.theta.size(); ++j)
      if (e.free[static_cast<std::size_t>(j)]) p(k++) = (e.*field)(j);
  return p;
}

}  // namespace

int ControllerStructure::controller_states() const {
  int n = 0;
  for (const auto& e : elements) n += e.states;
  return n;
}

int ControllerStructure::parameter_count() const {
  int n = gain.parameter_count();
  for (const auto& e : elements)
    for (bool f : e.free) n += f ? 1 : 0;
  return n;
}

Eigen::VectorXd ControllerStructure::parameters() const {
  return collect(*this, gain.parameters(), &ControllerElement::theta);
}
Eigen::VectorXd ControllerStructure::lower_bounds() const {
  return collect(*this, gain.lower_bounds(), &ControllerElement::lower);
}
Eigen::VectorXd ControllerStructure::upper_bounds() const {
  return collect(*this, gain.upper_bounds(), &ControllerElement::upper);
}

Eigen::MatrixXd ControllerStructure::augmented_gain(const Eigen::VectorXd& p) const {
  if (p.size() != parameter_count())
    throw DimensionError("controller: " + std::to_string(p.size()) + " parameters, expected " +
                         std::to_string(parameter_count()));
  const Eigen::Index nu = gain.value.rows(), ny = gain.value.cols(), nc = controller_states();
  Eigen::MatrixXd Ka = Eigen::MatrixXd::Zero(nu + nc, ny + nc);
  Eigen::Index k = gain.parameter_count();
  Ka.topLeftCorner(nu, ny) = gain.gain(p.head(k));
  Eigen::Index o = 0;
  for (const auto& e : elements) {
    place(e, e.realize(element_theta(e, p, k)), nu, ny, o, Ka);
    o += e.states;
  }
  return Ka;
}

Eigen::VectorXd ControllerStructure::chain(const Eigen::VectorXd& p,
                                           const Eigen::MatrixXd& dJ_dKa) const {
  const Eigen::Index nu = gain.value.rows(), ny = gain.value.cols();
  Eigen::VectorXd g(parameter_count());
  Eigen::Index k = gain.parameter_count();
  g.head(k) = gain.pack(dJ_dKa.topLeftCorner(nu, ny));
  Eigen::Index o = 0;
  for (const auto& e : elements) {
    Eigen::Index q = k;  // first free parameter of this element in p
    const Eigen::VectorXd t = element_theta(e, p, k);
    const auto d = e.derivatives(t);
    for (Eigen::Index j = 0; j < t.size(); ++j)
      if (e.free[static_cast<std::size_t>(j)])
        g(q++) = contract(e, d[static_cast<std::size_t>(j)], nu, ny, o, dJ_dKa);
    o += e.states;
  }
  return g;
}

void ControllerStructure::assign(const Eigen::VectorXd& p) {
  Eigen::Index k = gain.parameter_count();
  gain.value = gain.gain(p.head(k));
  for (auto& e : elements) e.theta = element_theta(e, p, k);
}

H2Plant ControllerStructure::augment(const H2Plant& p) const {
  const Eigen::Index nc = controller_states();
  if (nc == 0) return p;
  const Eigen::Index nx = p.A.rows(), nu = p.B.cols(), ny = p.C.rows();
  H2Plant a;
  a.name = p.name;
  a.A = Eigen::MatrixXd::Zero(nx + nc, nx + nc);
  a.A.topLeftCorner(nx, nx) = p.A;
  a.B = Eigen::MatrixXd::Zero(nx + nc, nu + nc);
  a.B.topLeftCorner(nx, nu) = p.B;
  a.B.bottomRightCorner(nc, nc).setIdentity();
  a.C = Eigen::MatrixXd::Zero(ny + nc, nx + nc);
  a.C.topLeftCorner(ny, nx) = p.C;
  a.C.bottomRightCorner(nc, nc).setIdentity();
  a.G = Eigen::MatrixXd::Zero(nx + nc, p.G.cols());
  a.G.topRows(nx) = p.G;
  a.W = p.W;
  a.Cz = Eigen::MatrixXd::Zero(p.Cz.rows(), nx + nc);
  a.Cz.leftCols(nx) = p.Cz;
  a.Dz = Eigen::MatrixXd::Zero(p.Dz.rows(), nu + nc);
  a.Dz.leftCols(nu) = p.Dz;
  a.Wz = p.Wz;
  a.Cr = Eigen::MatrixXd::Zero(p.Cr.rows(), nx + nc);
  a.Cr.leftCols(nx) = p.Cr;
  a.Dr = Eigen::MatrixXd::Zero(p.Dr.rows(), nu + nc);
  a.Dr.leftCols(nu) = p.Dr;
  a.rms_names = p.rms_names;
  a.rms_limits = p.rms_limits;
  return a;
}

void ControllerStructure::check(int ny, int nu) const {
  gain.check();
  if (gain.value.rows() != nu || gain.value.cols() != ny)
    throw DimensionError("controller: static gain is " + std::to_string(gain.value.rows()) + "x" +
                         std::to_string(gain.value.cols()) + ", expected " + std::to_string(nu) +
                         "x" + std::to_string(ny));
  for (const auto& e : elements) e.check(ny, nu);
}

StateSpace controller_state_space(const ControllerStructure& structure, const Eigen::VectorXd& p,
                                  const std::vector<std::string>& measured,
                                  const std::vector<std::string>& inputs) {
  const Eigen::MatrixXd Ka = structure.augmented_gain(p);
  const Eigen::Index nu = structure.gain.value.rows(), ny = structure.gain.value.cols(),
                     nc = structure.controller_states();
  if (static_cast<Eigen::Index>(measured.size()) != ny ||
      static_cast<Eigen::Index>(inputs.size()) != nu)
    throw DimensionError("controller_state_space: " + std::to_string(measured.size()) +
                         " measured and " + std::to_string(inputs.size()) + " input names for a " +
                         std::to_string(nu) + "x" + std::to_string(ny) + " controller");
  auto named = [](const std::string& n) {
    Signal s;
    s.name = n;
    return s;
  };
  SignalList x, in, out;
  for (const auto& e : structure.elements)
    for (int i = 0; i < e.states; ++i) x.push_back(named(e.name + ".x" + std::to_string(i + 1)));
  for (const auto& m : measured) in.push_back(named(m));
  for (const auto& u : inputs) out.push_back(named(u));
  return StateSpace::without_disturbances(Ka.bottomRightCorner(nc, nc), Ka.bottomLeftCorner(nc, ny),
                                          Ka.topRightCorner(nu, nc), Ka.topLeftCorner(nu, ny), x,
                                          in, out);
}

}  // namespace ase
