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
  if (c.hold != HoldKind::zero_order)
    return controller_called(c) + " has a " + std::string(hold_name(c.hold)) + " hold";
  if (c.law && c.law->state_gain && !c.state_gain)
    return controller_called(c) + " feeds back samples other than every plant state";
  if (c.state_gain) return "";
  if (!c.law || !c.law->error_feedback)
    return controller_called(c) + " has no linear law (C(z) on r - y, or u = -K x + kr r)";
  if (c.command_count() > 1)
    return controller_called(c) + " gives several commands from a law C(z) of one";
  return "";
}

LiftedLoop::LiftedLoop(const LinearLoop& loop) : controllers_(loop.controllers) {
  // The model's inputs that the controllers drive, command by command in task order, and
  // where each command's hold is among the holds.
  std::vector<Eigen::Index> driven, driving;
  Eigen::Index commands = 0;
  for (const SampledController& c : controllers_) {
    for (const std::string& input : c.drives) {
      driven.push_back(static_cast<Eigen::Index>(
          std::find(loop.input_names.begin(), loop.input_names.end(), input) -
          loop.input_names.begin()));
      driving.push_back(commands++);
    }
    if (c.drives.empty()) ++commands;  // an outer loop's one held output
  }
  // The plant from the driven inputs to every measured output and every state feedback's
  // K x: the modes the loops can move and see, as loop_poles takes them (a mode they cannot
  // is no loop pole).
  Eigen::Index rows = static_cast<Eigen::Index>(controllers_.size());
  for (const SampledController& c : controllers_) {
    gain_rows_.push_back(rows);
    if (c.state_gain) rows += c.state_gain->rows();
  }
  Eigen::MatrixXd C(rows, loop.model.A.rows());
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(driven.size()));
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    const SampledController& c = controllers_[j];
    const auto row = static_cast<Eigen::Index>(j), y = static_cast<Eigen::Index>(c.measured);
    C.row(row) = loop.model.C.row(y);
    D.row(row) = loop.model.D(y, driven);
    if (c.state_gain) C.middleRows(gain_rows_[j], c.state_gain->rows()) = *c.state_gain;
  }
  plant_ = minimal_realization(StateSpace{loop.model.A, loop.model.B(Eigen::all, driven), C, D});
  Eigen::Index at = plant_.states();
  for (const SampledController& c : controllers_) {
    law_states_.push_back(at);
    if (!c.state_gain && c.law && c.law->error_feedback) {
      laws_.emplace_back(to_state_space(*c.law->error_feedback));
      at += laws_.back()->states();
    } else {
      laws_.emplace_back();
    }
  }
  for (const SampledController& c : controllers_) {
    holds_.push_back(at);
    at += static_cast<Eigen::Index>(c.command_count());
  }
  for (const Eigen::Index k : driving) driving_holds_.push_back(holds_.front() + k);
  for (const SampledController& c : controllers_) {
    readings_.push_back(c.sensor_ticks ? std::optional(at++) : std::nullopt);
  }
  size_ = at;
}

Eigen::RowVectorXd LiftedLoop::measurement(std::size_t j) const {
  Eigen::RowVectorXd y = Eigen::RowVectorXd::Zero(size_);
  const auto row = static_cast<Eigen::Index>(j);
  y.head(plant_.states()) = plant_.C.row(row);
  for (std::size_t k = 0; k < driving_holds_.size(); ++k) {
    y(driving_holds_[k]) += plant_.D(row, static_cast<Eigen::Index>(k));
  }
  return y;
}

Eigen::RowVectorXd LiftedLoop::state_feedback(std::size_t j, Eigen::Index i) const {
  Eigen::RowVectorXd Kx = Eigen::RowVectorXd::Zero(size_);
  Kx.head(plant_.states()) = plant_.C.row(gain_rows_[j] + i);
  return Kx;
}

Eigen::RowVectorXd LiftedLoop::fed_back(std::size_t j) const {
  if (!readings_[j]) return measurement(j);
  return Eigen::RowVectorXd::Unit(size_, *readings_[j]);
}

Eigen::MatrixXd LiftedLoop::sense(std::size_t j) const {
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(size_, size_);
  S.row(*readings_[j]) = measurement(j);
  return S;
}

// Controller j's tick: its law's state and its holds, from what it reads and its reference.
Eigen::MatrixXd LiftedLoop::tick(std::size_t j) const {
  const SampledController& c = controllers_[j];
  // The reference as a row over the state: the set-point's (0) or an earlier hold.
  Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(size_);
  if (c.reference) r(hold(*c.reference)) = 1.0;
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(size_, size_);
  if (c.state_gain) {
    // u_i = -K_i x + kr_i r, every command from the state before the tick.
    for (Eigen::Index i = 0; i < c.state_gain->rows(); ++i) {
      S.row(hold(j, i)) = c.law->reference_gain[i] * r - state_feedback(j, i);
    }
    return S;
  }
  const StateSpace& law = *laws_[j];
  const Eigen::Index xc = law_states_[j], nc = law.states();
  const Eigen::RowVectorXd e = r - fed_back(j);
  // Both rows from the state before the tick: u = C_c x_c + D_c e, x_c' = A_c x_c + B_c e.
  S.row(hold(j)) = law.D(0, 0) * e;
  S.block(hold(j), xc, 1, nc) += law.C;
  S.middleRows(xc, nc) = law.B * e;
  S.block(xc, xc, nc, nc) += law.A;
  return S;
}

// The plant over h ns under the held commands; the controllers and holds stay.
Eigen::MatrixXd LiftedLoop::advance(SimTime h) {
  auto found = steps_.find(h);
  if (found == steps_.end())
    found = steps_.emplace(h, c2d(plant_, simtime_to_seconds(h), DiscretizationMethod::zoh)).first;
  const StateSpace& step = found->second;
  const Eigen::Index n = plant_.states();
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(size_, size_);
  S.topLeftCorner(n, n) = step.A;
  for (std::size_t k = 0; k < driving_holds_.size(); ++k) {
    S.block(0, driving_holds_[k], n, 1) = step.B.col(static_cast<Eigen::Index>(k));
  }
  return S;
}

std::vector<Eigen::Index> LiftedLoop::moved_states(const std::vector<bool>& ticking) const {
  std::vector<Eigen::Index> moved;
  for (Eigen::Index i = 0; i < plant_.states(); ++i) moved.push_back(i);
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    const Eigen::Index nc = ticking[j] && laws_[j] ? laws_[j]->states() : 0;
    for (Eigen::Index i = 0; i < nc; ++i) moved.push_back(law_states_[j] + i);
  }
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    if (!ticking[j]) continue;
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(controllers_[j].command_count()); ++i)
      moved.push_back(hold(j, i));
  }
  for (const std::optional<Eigen::Index>& reading : readings_) {
    if (reading) moved.push_back(*reading);
  }
  return moved;
}

Eigen::MatrixXd LiftedLoop::across(SimTime span, const std::vector<bool>& ticking) {
  // t = 0 and every ticking controller's and every sensor's tick in [0, span), in time
  // order, each once.
  std::vector<SimTime> instants{0};
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    if (readings_[j]) {
      for (SimTime t = 0; t < span; t += controllers_[j].sensor_ticks->period)
        instants.push_back(t);
    }
    if (!ticking[j]) continue;
    for (SimTime t = 0; t < span; t += controllers_[j].period) instants.push_back(t);
  }
  std::sort(instants.begin(), instants.end());
  instants.erase(std::unique(instants.begin(), instants.end()), instants.end());
  Eigen::MatrixXd map = Eigen::MatrixXd::Identity(size_, size_);
  for (std::size_t i = 0; i < instants.size(); ++i) {
    for (std::size_t j = 0; j < controllers_.size(); ++j) {
      if (readings_[j] && instants[i] % controllers_[j].sensor_ticks->period == 0)
        map = sense(j) * map;
    }
    for (std::size_t j = 0; j < controllers_.size(); ++j) {
      if (ticking[j] && instants[i] % controllers_[j].period == 0) map = tick(j) * map;
    }
    const SimTime next = i + 1 < instants.size() ? instants[i + 1] : span;
    map = advance(next - instants[i]) * map;
  }
  return map;
}

}  // namespace cosim
