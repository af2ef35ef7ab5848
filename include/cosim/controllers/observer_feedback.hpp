// State feedback u = -K x_hat + kr r (one command, or several) on the estimates of a discrete
// Luenberger observer that reads only the measured output (the scenario's output through the
// sensor), so that a state-feedback design runs as on hardware, without sampling the plant's
// states. The observer runs on the plant's exact ZOH model at the controller period,
//   x(k+1) = Ad x(k) + Bd u(k),  y(k) = C x(k),
// in one of the two forms of Franklin, Powell & Workman (Digital Control of Dynamic
// Systems, 8.2):
//  - predictive: x_hat(k+1) = Ad x_hat(k) + Bd u(k) + L (y(k) - C x_hat(k)); u(k) uses the
//    estimate made at k - 1. Estimation error e = x - x_hat: e(k+1) = (Ad - L C) e(k).
//  - current: x_bar(k) = Ad x_hat(k-1) + Bd u(k-1), x_hat(k) = x_bar(k) + L (y(k) -
//    C x_bar(k)); u(k) uses y(k). e(k+1) = (Ad - L C Ad) e(k).
// L is given, or placed by duality so that the error matrix has the requested poles.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "cosim/engine/discrete_controller.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

enum class ObserverForm { predictive, current };

// The gain L (one entry per state) that puts the eigenvalues of the form's error matrix at
// `poles`. Throws InputError when (Ad, C) is not observable (for the current form, when
// (Ad, C Ad) is not), or as place() does.
Eigen::VectorXd observer_gain(const StateSpace& zoh, ObserverForm form, const Roots& poles);

// The form's error matrix: Ad - L C (predictive) or Ad - L C Ad (current).
Eigen::MatrixXd observer_error_matrix(const StateSpace& zoh, ObserverForm form,
                                      const Eigen::VectorXd& L);

class ObserverFeedback final : public DiscreteController {
 public:
  // zoh: one input per command (u = -K x_hat + kr r, a row of K and an entry of kr each),
  // one output, no feedthrough D (the sample at a tick sees the output before the holds
  // change, and the model would need u(k-1) there). L and initial_estimate have one entry
  // per state of zoh, K one column per state, in its state order. Throws InputError when
  // the sizes disagree or a value is not finite.
  // state_names (one per state, in the model's order) label K, L and the estimate in
  // describe().
  ObserverFeedback(StateSpace zoh, ObserverForm form, Eigen::VectorXd L, Eigen::MatrixXd K,
                   Eigen::VectorXd kr, Eigen::VectorXd initial_estimate,
                   std::vector<std::string> state_names);

  std::size_t measurement_count() const override { return 1; }
  double update(double reference, std::span<const double> measured_output) override;
  std::size_t command_count() const override { return static_cast<std::size_t>(K_.rows()); }
  void update_commands(double reference, std::span<const double> measured_output,
                       std::span<double> commands) override;
  nlohmann::json describe() const override;
  // The law from [r, y] to u and, around zoh with r = 0, the closed loop over [x; x_hat]
  // (predictive) or [x; x_bar] (current): its eigenvalues are those of Ad - Bd K and of the
  // error matrix (the separation principle). With one command also the compensator C(z)
  // from y to -u (the observer and K).
  std::optional<ControlLaw> control_law() const override;

  // x_hat(k) after the k-th update for the current form; the estimate the next update
  // will use for the predictive one.
  const Eigen::VectorXd& estimate() const { return x_hat_; }

 private:
  StateSpace zoh_;
  std::vector<std::string> state_names_;
  ObserverForm form_;
  // One tick: the estimate and the commands u_ from y.
  void step(double reference, double y);

  Eigen::VectorXd L_;
  Eigen::MatrixXd K_;
  Eigen::VectorXd kr_;
  Eigen::VectorXd x_hat_;
  Eigen::VectorXd x_bar_;  // the current form's prediction, kept to allocate nothing
  Eigen::VectorXd u_;      // the commands of the last tick (the current form's u(k-1))
  bool started_ = false;
};

}  // namespace cosim
