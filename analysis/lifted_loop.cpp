#include "analysis/lifted_loop.hpp"

#include <algorithm>

#include "cosim/lti/discretize.hpp"
#include "cosim/lti/minimal_realization.hpp"

namespace cosim {

std::string controller_called(const SampledController& c) {
  return c.name.empty() ? "the controller" : "the controller '" + c.name + "'";
}

std::string lifting_refusal(const SampledController& c) {
  if (c.offset != 0) return controller_called(c) + " ticks at an offset";
  if (c.delay != 0) return controller_called(c) + " has a computation delay";
  if (c.jittered) return controller_called(c) + " has tick jitter";
  if (c.varying_execution) return controller_called(c) + " has an execution time that varies";
  if (c.drives_another_input) {
    return controller_called(c) +
           " drives a plant input of its own: loops over several plant inputs are not lifted yet";
  }
  if (c.hold != HoldKind::zero_order)
    return controller_called(c) + " has a " + std::string(hold_name(c.hold)) + " hold";
  if (!c.law || !c.law->error_feedback)
    return controller_called(c) + " has no linear law C(z) on r - y";
  return "";
}

LiftedLoop::LiftedLoop(const LinearLoop& loop) : controllers_(loop.controllers) {
  const auto command = static_cast<Eigen::Index>(
      std::find(loop.input_names.begin(), loop.input_names.end(), loop.command) -
      loop.input_names.begin());
  // The plant from the command to every measured output: the modes the loop can move
  // and see, as loop_poles takes them (a mode it cannot is no loop pole).
  const Eigen::Index m = static_cast<Eigen::Index>(controllers_.size());
  StateSpace seen{loop.model.A, loop.model.B.col(command), Eigen::MatrixXd(m, loop.model.A.cols()),
                  Eigen::MatrixXd(m, 1)};
  for (Eigen::Index j = 0; j < m; ++j) {
    const auto row = static_cast<Eigen::Index>(controllers_[static_cast<std::size_t>(j)].measured);
    seen.C.row(j) = loop.model.C.row(row);
    seen.D(j, 0) = loop.model.D(row, command);
  }
  plant_ = minimal_realization(seen);
  Eigen::Index at = plant_.states();
  for (const SampledController& c : controllers_) {
    law_states_.push_back(at);
    if (c.law && c.law->error_feedback) {
      laws_.emplace_back(to_state_space(*c.law->error_feedback));
      at += laws_.back()->states();
    } else {
      laws_.emplace_back();
    }
  }
  holds_ = at;
  size_ = at + m;
}

Eigen::RowVectorXd LiftedLoop::measurement(std::size_t j) const {
  Eigen::RowVectorXd y = Eigen::RowVectorXd::Zero(size_);
  y.head(plant_.states()) = plant_.C.row(static_cast<Eigen::Index>(j));
  y(command_hold()) += plant_.D(static_cast<Eigen::Index>(j), 0);
  return y;
}

// Controller j's tick: its law's state and its hold, from its measurement and reference.
Eigen::MatrixXd LiftedLoop::tick(std::size_t j) const {
  const StateSpace& law = *laws_[j];
  const Eigen::Index xc = law_states_[j], nc = law.states();
  // e = reference - y_j, as a row over the state.
  Eigen::RowVectorXd e = -measurement(j);
  if (const std::optional<std::size_t> source = controllers_[j].reference) e(hold(*source)) += 1.0;
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(size_, size_);
  // Both rows from the state before the tick: u = C_c x_c + D_c e, x_c' = A_c x_c + B_c e.
  S.row(hold(j)) = law.D(0, 0) * e;
  S.block(hold(j), xc, 1, nc) += law.C;
  S.middleRows(xc, nc) = law.B * e;
  S.block(xc, xc, nc, nc) += law.A;
  return S;
}

// The plant over h ns under the held command; the controllers and holds stay.
Eigen::MatrixXd LiftedLoop::advance(SimTime h) {
  auto found = steps_.find(h);
  if (found == steps_.end())
    found = steps_.emplace(h, c2d(plant_, simtime_to_seconds(h), DiscretizationMethod::zoh)).first;
  const StateSpace& step = found->second;
  const Eigen::Index n = plant_.states();
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(size_, size_);
  S.topLeftCorner(n, n) = step.A;
  S.block(0, command_hold(), n, 1) = step.B;
  return S;
}

std::vector<Eigen::Index> LiftedLoop::moved_states(std::size_t first) const {
  std::vector<Eigen::Index> moved;
  for (Eigen::Index i = 0; i < plant_.states(); ++i) moved.push_back(i);
  for (std::size_t j = first; j < controllers_.size(); ++j) {
    const Eigen::Index nc = laws_[j] ? laws_[j]->states() : 0;
    for (Eigen::Index i = 0; i < nc; ++i) moved.push_back(law_states_[j] + i);
  }
  for (std::size_t j = first; j < controllers_.size(); ++j) moved.push_back(hold(j));
  return moved;
}

Eigen::MatrixXd LiftedLoop::across(SimTime span, std::size_t first) {
  // t = 0 and every ticking controller's tick in [0, span), in time order, each once.
  std::vector<SimTime> instants{0};
  for (std::size_t j = first; j < controllers_.size(); ++j) {
    for (SimTime t = 0; t < span; t += controllers_[j].period) instants.push_back(t);
  }
  std::sort(instants.begin(), instants.end());
  instants.erase(std::unique(instants.begin(), instants.end()), instants.end());
  Eigen::MatrixXd map = Eigen::MatrixXd::Identity(size_, size_);
  for (std::size_t i = 0; i < instants.size(); ++i) {
    for (std::size_t j = first; j < controllers_.size(); ++j) {
      if (instants[i] % controllers_[j].period == 0) map = tick(j) * map;
    }
    const SimTime next = i + 1 < instants.size() ? instants[i + 1] : span;
    map = advance(next - instants[i]) * map;
  }
  return map;
}

}  // namespace cosim
