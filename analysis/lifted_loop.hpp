// Several digital controllers at their own periods around one plant, as one linear map of
// the loop's state over a span of whole periods: what the lifted analyses share
// (multirate_poles.hpp: the closed loop over the common period; cascade_loop_gains.hpp:
// each loop over its own period with the loops inside it closed). The state is the
// plant's (minimal from the driven inputs to the measured outputs and the state feedbacks'
// K x, as loop_poles takes it: a mode the loop can neither move nor see is no part of it),
// every controller's realization of C(z) (lti to_state_space; a state feedback has none),
// every held command, the commands a controller with a computation delay has computed and
// not yet written, and the held reading of each controller that reads a sensor ticking on
// its own (SampledController::sensor_ticks).
//
// A controller ticks at offset + k period and, with a delay, writes its holds delay later.
// At each instant, as the Simulator runs it (docs/timing.md): the delayed commands due are
// written to their holds; the sensors that tick there read y = C x + D u with the holds as
// they were just before the instant; then the due controllers run in task order: an error
// feedback measures y as the sensors do (or takes its sensor's held reading), e =
// reference - y with the reference the set-point (0) or an earlier controller's hold as it
// is at the instant (written there or before), updates its law's state and writes its
// command (to its hold, or to its pending command with a delay); a state feedback writes
// u_i = -K_i x + kr_i reference for each of its commands. Then the plant moves exactly to
// the next instant under the held commands (lti c2d, zoh).
#pragma once

#include <Eigen/Dense>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cosim/assembly/scenario_run.hpp"
#include "cosim/lti/state_space.hpp"

namespace cosim {

// "the controller 'speed'", or "the controller" for a single one without a name.
std::string controller_called(const SampledController& c);

// An error feedback C on e = reference - m as a law over [reference, m]: [C, -C].
StateSpace error_feedback_law(const TransferFunction& C);

// A law's realization over [reference, measured output] to its commands: an error
// feedback's [C, -C], or an observer-based law's own (ControlLaw::reference_and_output);
// none for a state feedback or a law without either.
std::optional<StateSpace> reference_and_measurement_law(const ControlLaw& law);

// Why the lifted loop does not cover c, "" when it does: jitter, an execution time that
// varies, a first-order or triangle hold, no linear law (one over the reference and the
// measurement, or state feedback over every plant state). Several controllers may each
// drive plant inputs of their own.
std::string lifting_refusal(const SampledController& c);

// A loop broken at one command of a controller, or at all of them: that command's hold (or,
// with a delay, its pending command) is the input. The controller writes its delayed
// commands whether it ticks or not; ticking, it updates its law's state and writes all its
// commands but the broken ones.
struct BrokenCommand {
  std::size_t controller;
  std::optional<Eigen::Index> command = 0;  // none: every command
};

class LiftedLoop {
 public:
  // A controller that ticks in across() must be covered (lifting_refusal ""); one that does
  // not may lack a linear law.
  explicit LiftedLoop(const LinearLoop& loop);

  Eigen::Index size() const { return size_; }
  // Where controller j's held output (its first command, or its i-th) is in the state.
  Eigen::Index hold(std::size_t j, Eigen::Index i = 0) const { return holds_[j] + i; }
  // Controller j's measurement y_j = C_j x + D_j u (u the held commands) as a row over the
  // state.
  Eigen::RowVectorXd measurement(std::size_t j) const;
  // What a state feedback j feeds back for its i-th command, K_i x, as a row over the state.
  Eigen::RowVectorXd state_feedback(std::size_t j, Eigen::Index i) const;
  // What controller j feeds back for its i-th command, -u_i with the reference at 0, as a
  // row over the state just before its tick: a state feedback's K_i x, a law's
  // -(C_c,i x_c + D_m,i y_j).
  Eigen::RowVectorXd fed_back(std::size_t j, Eigen::Index i) const;

  // The states that ticking the controllers j with ticking[j] moves: the plant's, those
  // controllers' law states, holds and pending commands, and the sensors' readings, in the
  // state's order.
  std::vector<Eigen::Index> moved_states(const std::vector<bool>& ticking) const;

  // The state just before t = start + span from the state just before t = start [ns], the
  // controllers j with ticking[j] ticking at their ticks in [start, start + span) and writing
  // their delayed commands there, and the others not at all: their law states, holds and
  // pending commands stay as they are; a broken command is as BrokenCommand says. The
  // sensors tick at theirs whichever controllers do. Each ticking period divides span.
  Eigen::MatrixXd across(SimTime start, SimTime span, const std::vector<bool>& ticking,
                         std::optional<BrokenCommand> broken = std::nullopt);
  // Where controller j's pending commands are, with a computation delay.
  std::optional<Eigen::Index> pending(std::size_t j) const { return pending_[j]; }
  // The plant's modes (in s) that grow and that the loops can neither move through their
  // commands nor see through what they read (lti/minimal_realization.hpp): left out of
  // the lifted state, so no loop pole shows them.
  const Roots& growing_hidden_modes() const { return growing_hidden_; }

 private:
  // The state just after instant t from the state just before it.
  Eigen::MatrixXd at(SimTime t, const std::vector<bool>& ticking,
                     const std::optional<BrokenCommand>& broken) const;
  // Controller j's tick into the instant's map so far (rows: the state after what came
  // before at t, over the state just before t), leaving its broken commands as they are.
  void tick(std::size_t j, Eigen::MatrixXd& instant,
            const std::optional<BrokenCommand>& broken) const;
  Eigen::MatrixXd advance(SimTime h);

  const std::vector<SampledController>& controllers_;
  // The plant's outputs: each controller's measurement (row j), then each state feedback's
  // K rows from gain_rows_[j] on; its inputs the driven plant inputs, behind these holds.
  StateSpace plant_;
  Roots growing_hidden_;
  std::vector<Eigen::Index> gain_rows_;
  std::vector<Eigen::Index> driving_holds_;            // B's columns' holds
  std::vector<std::optional<StateSpace>> laws_;        // none without a law C(z)
  std::vector<Eigen::Index> law_states_;               // where each law's state starts
  std::vector<Eigen::Index> holds_;                    // where each controller's holds start
  std::vector<std::optional<Eigen::Index>> pending_;   // and its pending commands, with a delay
  std::vector<std::optional<Eigen::Index>> readings_;  // where each held reading is, if any
  Eigen::Index size_ = 0;
  std::map<SimTime, StateSpace> steps_;  // the plant's ZOH model per interval length [ns]
};

}  // namespace cosim
