// A controller that runs at its own sample ticks: it reads the set-point and the sampled
// measurements and returns the command that the zero-order hold applies until the
// next tick (or gives several commands, one hold each: command_count, update_commands).
// Implementations keep their own discrete state.
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>

#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

// The linear part of a controller, as the loop analysis reads it: one of
//  - error feedback u = C(z) e on e = r - y (y its one measurement), C with its period;
//  - state feedback u = -K m + kr r on its measurements m, in its own order: a row of K
//    and an entry of kr per command.
// Limits and other nonlinear parts are left out; u_min and u_max say where the law holds.
struct ControlLaw {
  std::optional<TransferFunction> error_feedback;
  std::optional<Eigen::MatrixXd> state_gain;  // K: commands x measurements
  Eigen::VectorXd reference_gain = {};        // kr, one per row of state_gain
  // The limits u is clamped to: the law is the controller while u stays strictly inside.
  double u_min = -std::numeric_limits<double>::infinity();
  double u_max = std::numeric_limits<double>::infinity();
  // A law that is neither (an observer-based one) may give the sampled closed loop's state
  // matrix on its own plant model instead, with r = 0: the loop's poles are its eigenvalues.
  std::optional<Eigen::MatrixXd> closed_loop = std::nullopt;
  // And its map C(z) from the measured output to -u with r = 0 (u = -C(z) y): broken at
  // the plant input, the loop gain is C(z) P_zoh(z).
  std::optional<TransferFunction> output_feedback = std::nullopt;
  // And its realization from [r, y] (the reference and the measured output) to u, which
  // the loop's steady state and the lifted loop read: r enters such a law otherwise than
  // through e = r - y. A law that gives it gives output_feedback too.
  std::optional<StateSpace> reference_and_output = std::nullopt;
};

class DiscreteController {
 public:
  virtual ~DiscreteController() = default;
  // How many measurements update() expects, in the order the scenario lists them.
  virtual std::size_t measurement_count() const = 0;
  // One tick: set-point r and the measurements sampled at this tick; the command, or the
  // first of several.
  virtual double update(double reference, std::span<const double> measurements) = 0;
  // How many commands a tick gives, each to a hold of its own.
  virtual std::size_t command_count() const { return 1; }
  // One tick of a controller with several commands: all command_count() of them, in its
  // order, into `commands`. The engine calls it instead of update() when there are several;
  // by default it is update()'s one command.
  virtual void update_commands(double reference, std::span<const double> measurements,
                               std::span<double> commands) {
    commands[0] = update(reference, measurements);
  }
  // The design as computed or given (gains, coefficients), for summaries.
  virtual nlohmann::json describe() const = 0;
  // The linear law, for the loop's poles and margins; nullopt when it has none.
  virtual std::optional<ControlLaw> control_law() const { return std::nullopt; }
};

}  // namespace cosim
