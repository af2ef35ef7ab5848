#include "cosim/analysis/cascade_loop_gains.hpp"

#include <algorithm>

#include "analysis/lifted_loop.hpp"
#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/minimal_realization.hpp"

namespace cosim {

namespace {

std::string period_text(const SampledController& c) {
  return number_text(simtime_to_seconds(c.period)) + " s";
}

// Which controllers' outputs reach a plant input: each that drives one, and each whose
// output a reaching controller takes as reference (a reference comes before its reader).
std::vector<bool> reaching_inputs(const std::vector<SampledController>& controllers) {
  std::vector<bool> reaches(controllers.size());
  for (std::size_t j = controllers.size(); j-- > 0;) {
    reaches[j] = reaches[j] || !controllers[j].drives.empty();
    if (reaches[j] && controllers[j].reference) reaches[*controllers[j].reference] = true;
  }
  return reaches;
}

// How each controller stands to loop k, broken at its output.
struct LoopSides {
  std::vector<bool> inside;    // takes k's output as reference, through a chain: closed
  std::vector<bool> ticking;   // closed around the plant while k is broken: inside, or beside
  bool reaches_input = false;  // k's own output reaches a plant input
};

// Inside k and beside it (a loop on another plant input, or another branch of a
// cascade), the loops that reach a plant input are closed; k's outer loops (its
// reference's chain) and loops that reach none are frozen.
// reaches: reaching_inputs(controllers).
LoopSides sides_of(const std::vector<SampledController>& controllers, std::size_t k,
                   const std::vector<bool>& reaches) {
  const std::size_t n = controllers.size();
  std::vector<bool> outer(n, false);
  for (std::optional<std::size_t> j = controllers[k].reference; j; j = controllers[*j].reference) {
    outer[*j] = true;
  }
  LoopSides sides{std::vector<bool>(n, false), std::vector<bool>(n, false), reaches[k]};
  for (std::size_t j = k + 1; j < n; ++j) {
    const std::optional<std::size_t> r = controllers[j].reference;
    sides.inside[j] = r && (*r == k || sides.inside[*r]);
  }
  for (std::size_t j = 0; j < n; ++j) sides.ticking[j] = j != k && !outer[j] && reaches[j];
  return sides;
}

// Why loop k has no loop gain, "" when it has one.
std::string refusal(const std::vector<SampledController>& controllers, std::size_t k,
                    const LoopSides& sides) {
  for (std::size_t j = 0; j < controllers.size(); ++j) {
    if (j != k && !sides.ticking[j]) continue;
    if (std::string why = lifting_refusal(controllers[j]); !why.empty()) return why;
  }
  if (!sides.reaches_input) {
    return "no chain of controllers inside " + controller_called(controllers[k]) +
           " takes its output as reference: it drives nothing";
  }
  const SampledController& broken = controllers[k];
  for (std::size_t j = 0; j < controllers.size(); ++j) {
    const std::optional<SampledController::SensorTicks>& sensor = controllers[j].sensor_ticks;
    if ((j == k || sides.ticking[j]) && sensor && broken.period % sensor->period != 0) {
      return "the sensor '" + sensor->name + "' (every " +
             number_text(simtime_to_seconds(sensor->period)) + " s) that " +
             controller_called(controllers[j]) + " reads does not tick in step with " +
             controller_called(broken) + " (" + period_text(broken) +
             "): the loop would not repeat over each of its periods";
    }
  }
  for (std::size_t j = 0; j < controllers.size(); ++j) {
    if (!sides.ticking[j]) continue;
    const SampledController& closed = controllers[j];
    if (broken.period % closed.period != 0) {
      return "the period of " + controller_called(closed) + " (" + period_text(closed) +
             ") does not divide that of " + controller_called(broken) + " (" + period_text(broken) +
             "): the loops " + (sides.inside[j] ? "inside it" : "closed beside it") +
             " would not repeat over each of its periods";
    }
    if (static_cast<double>(broken.period / closed.period) > kMaxLiftedTicks) {
      return "the period of " + controller_called(broken) + " spans more than " +
             number_text(kMaxLiftedTicks) + " ticks of " + controller_called(closed);
    }
  }
  return "";
}

// P_k over one T_k, broken at k's command i: k's tick writes u to that command's hold, or
// with a computation delay to its pending command, written to the hold at t_k + delay (the
// old value gone either way), then the closed loops (inside and beside it, and k's other
// commands) run over [t_k, t_k + T_k); y is what k feeds back at its next tick, its
// measurement (C(z) acts on -y) or a state feedback's K_i x (u_i = -K_i x). With the delay,
// the hold's old value is a state of P_k. On the states
// that moves only: the frozen ones (the outer loops', k's law state) stay at rest from rest, and
// left in they would be modes at z = 1 beside an integrator's, which the minimal realization cannot
// then tell apart from it.
TransferFunction inner_closed_plant(LiftedLoop& lifted, const SampledController& c, std::size_t k,
                                    std::vector<bool> ticking, Eigen::Index command) {
  // With several commands k ticks for the others.
  ticking[k] = c.command_count() > 1;
  const Eigen::MatrixXd after =
      lifted.across(c.offset, c.period, ticking, BrokenCommand{k, command});
  // Where the tick writes u: the hold, or the pending command with a delay.
  const Eigen::Index hold = lifted.hold(k, command);
  const Eigen::Index written = lifted.pending(k) ? *lifted.pending(k) + command : hold;
  std::vector<Eigen::Index> moved = lifted.moved_states(ticking);
  for (const Eigen::Index i : {hold, written}) {
    if (!std::binary_search(moved.begin(), moved.end(), i))
      moved.insert(std::lower_bound(moved.begin(), moved.end(), i), i);
  }
  // A state whose old value acts on nothing over the period and is not fed back (a hold
  // written at k's tick before anything reads it, as k's other commands are) is no state of
  // P_k: left in, it would be a pole at 0 that rounding keeps from cancelling.
  const Eigen::RowVectorXd y =
      c.state_gain ? lifted.state_feedback(k, command) : lifted.measurement(k);
  std::erase_if(moved, [&](Eigen::Index m) {
    return m != written && after.col(m).isZero(0.0) && y(m) == 0.0;
  });
  const auto written_column = static_cast<Eigen::Index>(
      std::lower_bound(moved.begin(), moved.end(), written) - moved.begin());
  Eigen::MatrixXd A = after(moved, moved);
  A.col(written_column).setZero();  // after (I - e_w e_w'): the tick overwrites it
  const StateSpace P{A, after(moved, written), y(moved), Eigen::MatrixXd::Zero(1, 1),
                     simtime_to_seconds(c.period)};
  return minimal_transfer_function(P);
}

}  // namespace

std::vector<CascadeLoopGain> cascade_loop_gains(const LinearLoop& loop) {
  const std::vector<SampledController>& controllers = loop.controllers;
  std::vector<CascadeLoopGain> loops;
  std::optional<LiftedLoop> lifted;  // built for the first loop that has a gain
  const std::vector<bool> reaches = reaching_inputs(controllers);
  for (std::size_t k = 0; k < controllers.size(); ++k) {
    const SampledController& c = controllers[k];
    const LoopSides sides = sides_of(controllers, k, reaches);
    const std::string why = refusal(controllers, k, sides);
    // One loop per command, broken there with the others closed (one, for an outer loop).
    for (std::size_t i = 0; i < c.command_count(); ++i) {
      CascadeLoopGain gain{c.name, simtime_to_seconds(c.period), std::nullopt, why,
                           c.command_count() > 1 ? c.drives[i] : std::string()};
      if (why.empty()) {
        if (!lifted) lifted.emplace(loop);
        const bool alone =
            c.command_count() == 1 && std::none_of(sides.ticking.begin(), sides.ticking.end(),
                                                   [](bool closed) { return closed; });
        TransferFunction plant =
            inner_closed_plant(*lifted, c, k, sides.ticking, static_cast<Eigen::Index>(i));
        if (c.state_gain) {
          gain.gain = LoopGain{std::move(plant), alone ? "K (zI - Ad)^-1 Bd" : "K P_inner(z)"};
        } else if (c.law->error_feedback) {
          gain.gain = LoopGain{series(*c.law->error_feedback, plant),
                               alone ? "C(z) P_zoh(z)" : "C(z) P_inner(z)"};
        } else {  // an observer-based law, from y to -u: u = -C_obs(z) y
          gain.gain = LoopGain{series(*c.law->output_feedback, plant),
                               alone ? "C_obs(z) P_zoh(z)" : "C_obs(z) P_inner(z)"};
        }
      }
      loops.push_back(std::move(gain));
    }
  }
  return loops;
}

}  // namespace cosim
