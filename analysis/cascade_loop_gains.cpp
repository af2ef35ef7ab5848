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

// Whether controller k's output reaches the plant's command: it is the last controller, or
// a chain of controllers after it, each taking the one before as reference, ends there.
bool reaches_command(const std::vector<SampledController>& controllers, std::size_t k) {
  std::vector<bool> moved(controllers.size(), false);  // by k's output
  moved[k] = true;
  for (std::size_t j = k + 1; j < controllers.size(); ++j) {
    moved[j] = controllers[j].reference && moved[*controllers[j].reference];
  }
  return moved.back();
}

// Why loop k has no loop gain, "" when it has one.
std::string refusal(const std::vector<SampledController>& controllers, std::size_t k) {
  // Another plant input's loop stays closed around the plant whichever loop is broken,
  // which these gains (each loop with the ones inside it closed) do not model.
  const auto drives = [](const SampledController& c) { return !c.drives.empty(); };
  if (std::count_if(controllers.begin(), controllers.end(), drives) > 1) {
    return "the controllers drive several plant inputs: their loop gains are not computed yet";
  }
  for (std::size_t j = k; j < controllers.size(); ++j) {
    if (std::string why = lifting_refusal(controllers[j]); !why.empty()) return why;
  }
  if (!reaches_command(controllers, k)) {
    return "no chain of controllers inside " + controller_called(controllers[k]) +
           " takes its output as reference: it drives nothing";
  }
  const SampledController& outer = controllers[k];
  for (std::size_t j = k + 1; j < controllers.size(); ++j) {
    const SampledController& inner = controllers[j];
    if (outer.period % inner.period != 0) {
      return "the period of " + controller_called(inner) + " (" + period_text(inner) +
             ") does not divide that of " + controller_called(outer) + " (" + period_text(outer) +
             "): the loops inside it would not repeat over each of its periods";
    }
    if (static_cast<double>(outer.period / inner.period) > kMaxLiftedTicks) {
      return "the period of " + controller_called(outer) + " spans more than " +
             number_text(kMaxLiftedTicks) + " ticks of " + controller_called(inner);
    }
  }
  return "";
}

// P_k over one T_k: k's tick writes its hold u (its old value gone), then the loops inside
// run over [0, T_k); y is what k measures at its next tick. On the states that moves only:
// the frozen ones (the outer loops', k's law state) stay at rest from rest, and left in
// they would be modes at z = 1 beside an integrator's, which the minimal realization
// cannot then tell apart from it.
TransferFunction inner_closed_plant(LiftedLoop& lifted, const SampledController& c, std::size_t k) {
  const Eigen::MatrixXd after = lifted.across(c.period, k + 1);
  const Eigen::Index hold = lifted.hold(k);
  std::vector<Eigen::Index> moved = lifted.moved_states(k + 1);
  const auto at = moved.insert(std::lower_bound(moved.begin(), moved.end(), hold), hold);
  const auto hold_column = static_cast<Eigen::Index>(at - moved.begin());
  Eigen::MatrixXd A = after(moved, moved);
  A.col(hold_column).setZero();  // after (I - e_hold e_hold'): the tick overwrites the hold
  const StateSpace P{A, after(moved, hold), lifted.measurement(k)(moved),
                     Eigen::MatrixXd::Zero(1, 1), c.law->error_feedback->period_s};
  return minimal_transfer_function(P);
}

}  // namespace

std::vector<CascadeLoopGain> cascade_loop_gains(const LinearLoop& loop) {
  const std::vector<SampledController>& controllers = loop.controllers;
  std::vector<CascadeLoopGain> loops;
  std::optional<LiftedLoop> lifted;  // built for the first loop that has a gain
  for (std::size_t k = 0; k < controllers.size(); ++k) {
    const SampledController& c = controllers[k];
    CascadeLoopGain gain{c.name, simtime_to_seconds(c.period), std::nullopt,
                         refusal(controllers, k)};
    if (gain.refusal.empty()) {
      if (!lifted) lifted.emplace(loop);
      gain.gain = LoopGain{series(*c.law->error_feedback, inner_closed_plant(*lifted, c, k)),
                           k + 1 == controllers.size() ? "C(z) P_zoh(z)" : "C(z) P_inner(z)"};
    }
    loops.push_back(std::move(gain));
  }
  return loops;
}

}  // namespace cosim
