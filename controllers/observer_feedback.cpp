#include "cosim/controllers/observer_feedback.hpp"

#include <cmath>

#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"
#include "cosim/lti/pole_placement.hpp"
#include "cosim/lti/state_space.hpp"
#include "gains_json.hpp"
#include "roots_json.hpp"

namespace cosim {

namespace {

// The output map the form corrects with: C, or C Ad for the current form (its error is
// e(k+1) = (I - L C) Ad e(k), whose eigenvalues are those of Ad - L C Ad).
Eigen::RowVectorXd corrected_output(const StateSpace& zoh, ObserverForm form) {
  const Eigen::RowVectorXd C = zoh.C.row(0);
  return form == ObserverForm::current ? Eigen::RowVectorXd(C * zoh.A) : C;
}

}  // namespace

Eigen::VectorXd observer_gain(const StateSpace& zoh, ObserverForm form, const Roots& poles) {
  if (zoh.C.rows() != 1) throw InputError("observer: the plant must have one measured output");
  // Duality: eig(A - L c) = eig(A' - c' L'), a state-feedback placement on (A', c').
  const Eigen::RowVectorXd c = corrected_output(zoh, form);
  try {
    return place(zoh.A.transpose(), c.transpose(), poles).transpose();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.find("not controllable") == std::string::npos) throw;
    throw InputError(
        std::string("observer: the plant's states are not observable from the measured "
                    "output through the ZOH model") +
        (form == ObserverForm::current ? " (for the current form: from C Ad)" : ""));
  }
}

Eigen::MatrixXd observer_error_matrix(const StateSpace& zoh, ObserverForm form,
                                      const Eigen::VectorXd& L) {
  return zoh.A - L * corrected_output(zoh, form);
}

ObserverFeedback::ObserverFeedback(StateSpace zoh, ObserverForm form, Eigen::VectorXd L,
                                   Eigen::MatrixXd K, Eigen::VectorXd kr,
                                   Eigen::VectorXd initial_estimate,
                                   std::vector<std::string> state_names)
    : zoh_(std::move(zoh)),
      state_names_(std::move(state_names)),
      form_(form),
      L_(std::move(L)),
      K_(std::move(K)),
      kr_(std::move(kr)),
      x_hat_(std::move(initial_estimate)),
      x_bar_(x_hat_.size()),
      u_(Eigen::VectorXd::Zero(K_.rows())) {
  const Eigen::Index n = zoh_.A.rows();
  if (zoh_.C.rows() != 1) throw InputError("observer: the plant model must have one output");
  if (K_.rows() == 0 || zoh_.B.cols() != K_.rows() || kr_.size() != K_.rows()) {
    throw InputError("observer: the plant model has " + std::to_string(zoh_.B.cols()) +
                     " inputs, K " + std::to_string(K_.rows()) + " rows and kr " +
                     std::to_string(kr_.size()) + " entries: one each per command");
  }
  if (!zoh_.D.isZero()) {
    throw InputError(
        "observer: the measured output depends on the command directly (feedthrough D), "
        "which the observer's model x(k+1) = Ad x + Bd u, y = C x leaves out");
  }
  if (L_.size() != n || K_.cols() != n || x_hat_.size() != n ||
      state_names_.size() != static_cast<std::size_t>(n)) {
    throw InputError(
        "observer: L, K, the initial estimate and the state names need one entry per state (" +
        std::to_string(n) + ")");
  }
  if (!L_.allFinite() || !K_.allFinite() || !x_hat_.allFinite() || !kr_.allFinite()) {
    throw InputError("observer: L, K, kr and the initial estimate must be finite");
  }
}

void ObserverFeedback::step(double reference, double y) {
  const auto C = zoh_.C.row(0);
  if (form_ == ObserverForm::current) {
    // x_bar(0) is the initial estimate itself: there is no command before the first tick.
    if (started_) {
      x_bar_.noalias() = zoh_.A * x_hat_;
      x_bar_.noalias() += zoh_.B * u_;  // u_ is still u(k-1)
    } else {
      x_bar_ = x_hat_;
    }
    x_hat_ = x_bar_ + L_ * (y - C.dot(x_bar_));
    u_.noalias() = -K_ * x_hat_;
    u_ += kr_ * reference;
    started_ = true;
    return;
  }
  u_.noalias() = -K_ * x_hat_;
  u_ += kr_ * reference;
  const double innovation = y - C.dot(x_hat_);
  x_bar_.noalias() = zoh_.A * x_hat_;
  x_hat_.noalias() = zoh_.B * u_;
  x_hat_ += x_bar_ + L_ * innovation;
}

double ObserverFeedback::update(double reference, std::span<const double> measured_output) {
  step(reference, measured_output[0]);
  return u_[0];
}

void ObserverFeedback::update_commands(double reference, std::span<const double> measured_output,
                                       std::span<double> commands) {
  step(reference, measured_output[0]);
  for (Eigen::Index i = 0; i < u_.size(); ++i) commands[static_cast<std::size_t>(i)] = u_[i];
}

std::optional<ControlLaw> ObserverFeedback::control_law() const {
  const Eigen::Index n = zoh_.A.rows(), m = K_.rows();
  const Eigen::MatrixXd& Ad = zoh_.A;
  const Eigen::MatrixXd& Bd = zoh_.B;
  const Eigen::RowVectorXd Cd = zoh_.C.row(0);
  const Eigen::MatrixXd BK = Bd * K_;
  const Eigen::MatrixXd LC = L_ * Cd;
  // The compensator from y to -u = K x_hat, over the observer's own state x_c; r adds
  // kr r to u, and Bd kr r to the state's update.
  StateSpace c;
  if (form_ == ObserverForm::predictive) {
    // x_c = x_hat: x_hat+ = (Ad - Bd K - L C) x_hat + L y.
    c = {Ad - BK - LC, L_, K_, Eigen::MatrixXd::Zero(m, 1), zoh_.period_s};
  } else {
    // x_c = x_bar: x_hat = L y + (I - L C) x_bar, x_bar+ = (Ad - Bd K) x_hat.
    const Eigen::MatrixXd I_LC = Eigen::MatrixXd::Identity(n, n) - LC;
    c = {(Ad - BK) * I_LC, (Ad - BK) * L_, K_ * I_LC, K_ * L_, zoh_.period_s};
  }
  StateSpace from_r_and_y{c.A, Eigen::MatrixXd(n, 2), -c.C, Eigen::MatrixXd(m, 2), c.period_s};
  from_r_and_y.B << Bd * kr_, c.B;
  from_r_and_y.D << kr_, -c.D;
  // Around the plant, u = -(C_c x_c + D_c C x): x+ = (Ad - Bd D_c C) x - Bd C_c x_c and
  // x_c+ = A_c x_c + B_c C x.
  Eigen::MatrixXd closed(2 * n, 2 * n);
  closed << Ad - Bd * c.D * Cd, -Bd * c.C, c.B * Cd, c.A;
  ControlLaw law;
  law.closed_loop = std::move(closed);
  if (m == 1) law.output_feedback = to_transfer_function(c);
  law.reference_and_output = std::move(from_r_and_y);
  return law;
}

nlohmann::json ObserverFeedback::describe() const {
  const Eigen::VectorXcd poles = observer_error_matrix(zoh_, form_, L_).eigenvalues();
  // K and L in the model's state order, which `states` names (the listed order may differ);
  // with several commands K by rows and kr a list, as the scenario gives them.
  nlohmann::json d{{"type", "state_feedback"}, {"states", state_names_}};
  write_gains(d, K_, kr_);
  d["observer"] = {{"form", form_ == ObserverForm::current ? "current" : "predictive"},
                   {"L", to_vector(L_)},
                   {"poles", roots_json(Roots(poles.begin(), poles.end()))}};
  return d;
}

}  // namespace cosim
