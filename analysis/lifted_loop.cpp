#include "analysis/lifted_loop.hpp"

#include <algorithm>
#include <utility>

#include "cosim/lti/discretize.hpp"
#include "cosim/lti/minimal_realization.hpp"

namespace cosim {

std::string controller_called(const SampledController& c) {
  return c.name.empty() ? "the controller" : "the controller '" + c.name + "'";
}

StateSpace error_feedback_law(const TransferFunction& C) {
  const StateSpace c = to_state_space(C);
  StateSpace law{c.A, Eigen::MatrixXd(c.states(), 2), c.C, Eigen::MatrixXd(1, 2), c.period_s};
  law.B << c.B, -c.B;
  law.D << c.D(0, 0), -c.D(0, 0);
  return law;
}

std::optional<StateSpace> reference_and_measurement_law(const ControlLaw& law) {
  if (law.state_gain) return std::nullopt;
  if (law.error_feedback) return error_feedback_law(*law.error_feedback);
  return law.reference_and_output;
}

std::string lifting_refusal(const SampledController& c) {
  if (c.jittered) return controller_called(c) + " has tick jitter";
  if (c.varying_execution) return controller_called(c) + " has an execution time that varies";
  if (c.hold != HoldKind::zero_order)
    return controller_called(c) + " has a " + std::string(hold_name(c.hold)) + " hold";
  if (c.law && c.law->state_gain && !c.state_gain)
    return controller_called(c) + " feeds back samples other than every plant state";
  if (c.state_gain) return "";
  if (!c.law || !reference_and_measurement_law(*c.law))
    return controller_called(c) +
           " has no linear law (C(z) on r - y, an observer's, or u = -K x + kr r)";
  if (static_cast<std::size_t>(reference_and_measurement_law(*c.law)->outputs()) !=
      c.command_count())
    return controller_called(c) + " gives several commands from a law of one";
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
  MinimalSplit split = minimal_split({loop.model.A, loop.model.B(Eigen::all, driven), C, D});
  plant_ = std::move(split.minimal);
  growing_hidden_ = std::move(split.growing);
  Eigen::Index at = plant_.states();
  for (const SampledController& c : controllers_) {
    law_states_.push_back(at);
    laws_.push_back(!c.state_gain && c.law ? reference_and_measurement_law(*c.law) : std::nullopt);
    if (laws_.back()) at += laws_.back()->states();
  }
  for (const SampledController& c : controllers_) {
    holds_.push_back(at);
    at += static_cast<Eigen::Index>(c.command_count());
  }
  for (const Eigen::Index k : driving) driving_holds_.push_back(holds_.front() + k);
  for (const SampledController& c : controllers_) {
    pending_.push_back(c.delay != 0 ? std::optional(at) : std::nullopt);
    if (c.delay != 0) at += static_cast<Eigen::Index>(c.command_count());
  }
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

Eigen::RowVectorXd LiftedLoop::fed_back(std::size_t j, Eigen::Index i) const {
  if (controllers_[j].state_gain) return state_feedback(j, i);
  // -u_i = -(C_c,i x_c + D_m,i m) with r = 0.
  const StateSpace& law = *laws_[j];
  Eigen::RowVectorXd minus_u = -law.D(i, 1) * measurement(j);
  minus_u.segment(law_states_[j], law.states()) -= law.C.row(i);
  return minus_u;
}

namespace {

// Whether t is one of offset + k period (k any integer).
bool on_series(SimTime t, SimTime offset, SimTime period) { return (t - offset) % period == 0; }

}  // namespace

// Controller j's tick: its law's state and its command, from what it reads and its
// reference. `instant` holds the state as it is so far at t (earlier writes and ticks
// there) over the state just before t, from which the plant's outputs are measured.
void LiftedLoop::tick(std::size_t j, Eigen::MatrixXd& instant,
                      const std::optional<BrokenCommand>& broken) const {
  const SampledController& c = controllers_[j];
  const auto is_open = [&](Eigen::Index i) {
    return broken && broken->controller == j && (!broken->command || *broken->command == i);
  };
  // The reference as a row: the set-point's (0), or an earlier hold as it is at t.
  Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(size_);
  if (c.reference) r = instant.row(hold(*c.reference));
  const Eigen::Index written = pending_[j] ? *pending_[j] : hold(j);
  if (c.state_gain) {
    // u_i = -K_i x + kr_i r: x is continuous, the same before t and at t.
    for (Eigen::Index i = 0; i < c.state_gain->rows(); ++i) {
      if (!is_open(i))
        instant.row(written + i) = c.law->reference_gain[i] * r - state_feedback(j, i);
    }
    return;
  }
  const StateSpace& law = *laws_[j];
  const Eigen::Index xc = law_states_[j], nc = law.states();
  const Eigen::RowVectorXd m = readings_[j] ? instant.row(*readings_[j]) : measurement(j);
  // Both from the law's state before the tick: u = C_c x_c + D_r r + D_m m, x_c' = A_c x_c +
  // B_r r + B_m m.
  const Eigen::MatrixXd before = instant.middleRows(xc, nc);
  for (Eigen::Index i = 0; i < law.outputs(); ++i) {
    if (!is_open(i))
      instant.row(written + i) = law.C.row(i) * before + law.D(i, 0) * r + law.D(i, 1) * m;
  }
  instant.middleRows(xc, nc) = law.A * before + law.B.col(0) * r + law.B.col(1) * m;
}

Eigen::MatrixXd LiftedLoop::at(SimTime t, const std::vector<bool>& ticking,
                               const std::optional<BrokenCommand>& broken) const {
  const auto is_broken = [&](std::size_t j) { return broken && broken->controller == j; };
  Eigen::MatrixXd instant = Eigen::MatrixXd::Identity(size_, size_);
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    const SampledController& c = controllers_[j];
    if (!(ticking[j] || is_broken(j)) || !pending_[j] ||
        !on_series(t, c.offset + c.delay, c.period))
      continue;
    const auto commands = static_cast<Eigen::Index>(c.command_count());
    instant.middleRows(hold(j), commands) = instant.middleRows(*pending_[j], commands);
  }
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    const std::optional<SampledController::SensorTicks>& sensor = controllers_[j].sensor_ticks;
    if (readings_[j] && on_series(t, sensor->offset, sensor->period))
      instant.row(*readings_[j]) = measurement(j);
  }
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    const SampledController& c = controllers_[j];
    if (ticking[j] && on_series(t, c.offset, c.period)) {
      tick(j, instant, broken);
    }
  }
  return instant;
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
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    if (!ticking[j] || !pending_[j]) continue;
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(controllers_[j].command_count()); ++i)
      moved.push_back(*pending_[j] + i);
  }
  for (const std::optional<Eigen::Index>& reading : readings_) {
    if (reading) moved.push_back(*reading);
  }
  return moved;
}

Eigen::MatrixXd LiftedLoop::across(SimTime start, SimTime span, const std::vector<bool>& ticking,
                                   std::optional<BrokenCommand> broken) {
  // start and every instant of [start, start + span) where a ticking controller ticks or
  // writes, or a sensor ticks, in time order, each once.
  std::vector<SimTime> instants{start};
  const auto add_series = [&](SimTime offset, SimTime period) {
    const SimTime phase = ((offset - start) % period + period) % period;
    for (SimTime t = start + phase; t < start + span; t += period) instants.push_back(t);
  };
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    const SampledController& c = controllers_[j];
    if (readings_[j]) add_series(c.sensor_ticks->offset, c.sensor_ticks->period);
    if (ticking[j]) add_series(c.offset, c.period);
    const bool writes = ticking[j] || (broken && broken->controller == j);
    if (writes && c.delay != 0) add_series(c.offset + c.delay, c.period);
  }
  std::sort(instants.begin(), instants.end());
  instants.erase(std::unique(instants.begin(), instants.end()), instants.end());
  Eigen::MatrixXd map = Eigen::MatrixXd::Identity(size_, size_);
  for (std::size_t i = 0; i < instants.size(); ++i) {
    map = at(instants[i], ticking, broken) * map;
    const SimTime next = i + 1 < instants.size() ? instants[i + 1] : start + span;
    map = advance(next - instants[i]) * map;
  }
  return map;
}

}  // namespace cosim
