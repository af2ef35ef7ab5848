// The loop at rest for constant inputs: the plant's equilibrium together with every
// controller's, what the final value (final_value.hpp: y's steady state) and the operating
// point (operating_point.hpp: the states and plant inputs there) both solve.
//
// Solved for z = [x; x_c; u] (plant states, every controller's states, every command) from
//   A x + B_u u = -B w                 (the plant at rest, w the other inputs' constants)
//   each linear law at rest on its reference and its measurement m = y_m + n, y_m = C_m x +
//   D_mu u + D_m w (n its sensor's noise): an error feedback's u = C(z) e on e = reference - m
//   (C(s) when analog), or a law over both, as an observer-based one is
//   each state feedback's u_i = -K_i x + kr_i reference
//   each controller without a linear law, assumed to hold y_m at its reference (as
//   integral action does; the operating point only)
// with the reference a set-point's constant or an earlier controller's u. The equilibrium
// of the loop of constant inputs is its steady state however the controllers' rates
// differ: a stable loop has one rest over any common period, and a constant one is it.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "cosim/assembly/scenario_run.hpp"

namespace cosim {

// A controller at rest: a linear law from [reference, m] to u, m = y_m + n (in z, or in s
// when analog; an error feedback C e on e = reference - m is [C, -C]), a state feedback u_i
// = -K_i x + kr_i reference, a controller assumed to hold y_m at its reference, or none of
// these in open loop, where the set-point is the command.
struct RestController {
  std::optional<StateSpace> law;     // from [reference, m] to u
  std::optional<Eigen::MatrixXd> K;  // state feedback, over the model's states, a row per command
  Eigen::VectorXd kr;
  bool assumed_holding = false;          // no linear law: assumed to hold y_m at its reference
  Eigen::Index measured = 0;             // the model's output an error feedback reads
  double noise = 0.0;                    // n: its sensor's noise signal's constant
  std::optional<std::size_t> reference;  // the controller whose output is its reference
  double setpoint = 0.0;                 // else the set-point's constant
  std::vector<Eigen::Index> drives;      // the model's inputs of its commands; none: a reference
  double u_min = -std::numeric_limits<double>::infinity();
  double u_max = std::numeric_limits<double>::infinity();

  Eigen::Index commands() const { return std::max<Eigen::Index>(1, std::ssize(drives)); }
  bool open_loop() const { return !law && !K && !assumed_holding; }
};

// Where `name` is in a model's input or output names (their size when it is not).
Eigen::Index name_index(const std::vector<std::string>& names, const std::string& name);

// How a scenario's controllers are taken at rest.
struct RestTerms {
  // The constant a set-point settles to; empty when it has none.
  std::function<std::optional<double>(const Signal&)> constant;
  std::vector<double> noise;  // each controller's sensor noise constant, specs' order
  // A controller without a linear law is assumed to hold its measurement at its reference
  // (else it has no rest to solve).
  bool assume_lawless_holding = false;
};

// The loop's controllers at rest: the digital ones (LinearLoop::controllers, with `specs`
// their specs in the same order), the analog one, or the open loop's set-point on the
// command. Empty, with a reason, when one has no linear law (and none is assumed) or its
// set-point has no constant.
std::variant<std::vector<RestController>, std::string> rest_controllers(
    const ScenarioRun& run, const std::vector<const ControllerSpec*>& specs,
    const RestTerms& terms);

class SteadyState {
 public:
  // Which of the plant's states the rest is solved over.
  enum class Over {
    // The minimal realization that y, the measurements and the state feedbacks see: a mode
    // they do not see either decays (stable: it ends at 0) or drifts without bearing on y
    // (a rotor angle under a speed loop, whose rate is not 0 at rest).
    seen_modes,
    // Every state but those that feed nothing (no column of A among the others, none in
    // those rows): they integrate the others and have no rest value, only a rate.
    resting_states,
  };

  SteadyState(const LinearBlock& model, Eigen::Index y, std::vector<RestController> controllers,
              Over over);

  struct Rest {
    double y;           // units of y
    Eigen::VectorXd u;  // every command, in the controllers' order
    Eigen::VectorXd x;  // the plant's states solved over (a realization's, for seen_modes)
    bool unique;        // false: the loop leaves some state free, on which y does not depend
  };

  // The rest for the other inputs' constants w (over the model's inputs, 0 where no signal
  // adds to an input); empty when there is none, or when y moves along a state the loop
  // leaves free.
  std::optional<Rest> solve(const Eigen::VectorXd& w) const;

  const std::vector<RestController>& controllers() const { return controllers_; }
  // For resting_states: the model's states solved over, in its order.
  const std::vector<Eigen::Index>& states() const { return states_; }

 private:
  // The rows of plant_'s C and D: y, each controller's measurement, each state feedback's K.
  static constexpr Eigen::Index kOutput = 0;
  Eigen::Index measured_row(std::size_t j) const { return 1 + static_cast<Eigen::Index>(j); }
  Eigen::RowVectorXd row_over(const Eigen::RowVectorXd& c, const Eigen::RowVectorXd& d,
                              const std::vector<Eigen::Index>& u_at, Eigen::Index size) const;
  StateSpace solved_plant(const LinearBlock& P, Eigen::Index y, Over over);

  // In this order: solved_plant reads controllers_ and fills gain_row_ and states_.
  std::vector<RestController> controllers_;
  std::vector<Eigen::Index> gain_row_;  // where each state feedback's K rows start in plant_
  std::vector<Eigen::Index> states_;
  StateSpace plant_;
};

}  // namespace cosim
