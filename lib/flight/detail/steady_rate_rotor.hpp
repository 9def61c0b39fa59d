#pragma once
/// @file
/// Internal to lib/flight: a rigid-blade RotorModel whose shaft turns at a steady angular
/// velocity about the in-plane hub axes (the airframe's pitch and roll rates as the blades feel
/// them). The rotor model's shaft-tilt DOFs (rotor_model.hpp) carry the rates: at every
/// evaluation the shaft angles are zero and their rates the given ones (the hub frame is the
/// airframe frame at that instant), and the shaft's inertia is made so large that its
/// acceleration, and so its coupling into the blade equations, vanishes (a prescribed motion).
/// The states are the blade states only. Errors of the prescription: products of the two rates
/// (O(p q), dropped in the angular acceleration) and 1e-8 relative from the finite inertia.

#include <memory>

#include "asekit/rotor/rotor_model.hpp"

namespace ase::detail {

class SteadyRateRotor : public NonlinearModel {
 public:
  /// p: rigid blades, no hub, tilt, speed DOF or dynamic inflow; rates (rad/s) about hub x, y.
  SteadyRateRotor(RotorParameters p, double roll_rate, double pitch_rate)
      : roll_rate_(roll_rate), pitch_rate_(pitch_rate) {
    p.shaft_tilt = true;
    p.pivot_distance = 0;
    const double big = 1e8 * p.num_blades * std::max(1.0, p.flap_inertia());
    p.body_inertia_roll = p.body_inertia_pitch = big;
    rotor_ = std::make_unique<RotorModel>(std::move(p));
    nq_ = rotor_->num_dofs();
    nb_ = nq_ - 2;
    for (int i = 0; i < nb_; ++i) states_.push_back(rotor_->states()[static_cast<size_t>(i)]);
    for (int i = 0; i < nb_; ++i) states_.push_back(rotor_->states()[static_cast<size_t>(nq_ + i)]);
  }

  const RotorModel& rotor() const { return *rotor_; }
  const SignalList& states() const override { return states_; }
  const SignalList& inputs() const override { return rotor_->inputs(); }
  const SignalList& disturbances() const override { return rotor_->disturbances(); }
  const SignalList& outputs() const override { return rotor_->outputs(); }
  double period() const override { return rotor_->period(); }

  void evaluate(double t, const Vector& x, const Vector& u, const Vector& w, Vector* xdot,
                Vector* y) const override {
    Vector X = Vector::Zero(2 * nq_);
    X.head(nb_) = x.head(nb_);
    X.segment(nq_, nb_) = x.tail(nb_);
    X(nq_ + nb_) = roll_rate_;
    X(nq_ + nb_ + 1) = pitch_rate_;
    Vector Xd;
    rotor_->evaluate(t, X, u, w, xdot ? &Xd : nullptr, y);
    if (xdot) {
      xdot->resize(2 * nb_);
      xdot->head(nb_) = Xd.head(nb_);
      xdot->tail(nb_) = Xd.segment(nq_, nb_);
    }
  }

 private:
  std::unique_ptr<RotorModel> rotor_;
  double roll_rate_ = 0, pitch_rate_ = 0;
  int nq_ = 0, nb_ = 0;
  SignalList states_;
};

}  // namespace ase::detail
