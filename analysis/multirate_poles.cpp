#include "cosim/analysis/multirate_poles.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/discretize.hpp"
#include "cosim/lti/minimal_realization.hpp"

namespace cosim {

namespace {

std::string called(const SampledController& c) {
  return c.name.empty() ? "the controller" : "the controller '" + c.name + "'";
}

// Why the lifted loop does not cover c; "" when it does.
std::string refusal(const SampledController& c) {
  if (c.offset != 0) return called(c) + " ticks at an offset";
  if (c.delay != 0) return called(c) + " has a computation delay";
  if (c.jittered) return called(c) + " has tick jitter";
  if (c.hold != HoldKind::zero_order)
    return called(c) + " has a " + std::string(hold_name(c.hold)) + " hold";
  if (!c.law || !c.law->error_feedback) return called(c) + " has no linear law C(z) on r - y";
  return "";
}

// The least common multiple of the periods, none when it spans more than kMaxLiftedTicks
// ticks of the shortest (periods a nanosecond apart have an enormous one).
std::optional<SimTime> common_period(const std::vector<SampledController>& controllers) {
  SimTime shortest = controllers.front().period, T = 1;
  for (const SampledController& c : controllers) shortest = std::min(shortest, c.period);
  for (const SampledController& c : controllers) {
    const SimTime factor = c.period / std::gcd(T, c.period);
    if (static_cast<double>(T) * static_cast<double>(factor) >
        kMaxLiftedTicks * static_cast<double>(shortest)) {
      return std::nullopt;
    }
    T *= factor;
  }
  return T;
}

// Every controller's tick in [0, T), in time order, each once.
std::vector<SimTime> tick_instants(const std::vector<SampledController>& controllers, SimTime T) {
  std::vector<SimTime> instants;
  for (const SampledController& c : controllers) {
    for (SimTime t = 0; t < T; t += c.period) instants.push_back(t);
  }
  std::sort(instants.begin(), instants.end());
  instants.erase(std::unique(instants.begin(), instants.end()), instants.end());
  return instants;
}

// The loop's state [x; x_c of each controller; each hold] and the matrices that move it.
class LiftedLoop {
 public:
  LiftedLoop(const LinearLoop& loop, Eigen::Index command) : controllers_(loop.controllers) {
    // The plant from the command to every measured output: the modes the loop can move
    // and see, as loop_poles takes them (a mode it cannot is no loop pole).
    const Eigen::Index m = static_cast<Eigen::Index>(controllers_.size());
    StateSpace seen{loop.model.A, loop.model.B.col(command),
                    Eigen::MatrixXd(m, loop.model.A.cols()), Eigen::MatrixXd(m, 1)};
    for (Eigen::Index j = 0; j < m; ++j) {
      const auto row =
          static_cast<Eigen::Index>(controllers_[static_cast<std::size_t>(j)].measured);
      seen.C.row(j) = loop.model.C.row(row);
      seen.D(j, 0) = loop.model.D(row, command);
    }
    plant_ = minimal_realization(seen);
    Eigen::Index at = plant_.states();
    for (const SampledController& c : controllers_) {
      laws_.push_back(to_state_space(*c.law->error_feedback));
      law_states_.push_back(at);
      at += laws_.back().states();
    }
    holds_ = at;
    size_ = at + m;
  }

  Eigen::Index size() const { return size_; }

  // Controller j's tick: its law's state and its hold, from its measurement and reference.
  Eigen::MatrixXd tick(std::size_t j) const {
    const StateSpace& law = laws_[j];
    const Eigen::Index n = plant_.states(), xc = law_states_[j], nc = law.states();
    const Eigen::Index row = static_cast<Eigen::Index>(j);
    // e = reference - C_j x - D_j u, as a row over the state.
    Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(size_);
    if (const std::optional<std::size_t> source = controllers_[j].reference) e(hold(*source)) = 1.0;
    e.head(n) -= plant_.C.row(row);
    e(command_hold()) -= plant_.D(row, 0);
    Eigen::MatrixXd S = Eigen::MatrixXd::Identity(size_, size_);
    // Both rows from the state before the tick: u = C_c x_c + D_c e, x_c' = A_c x_c + B_c e.
    S.row(hold(j)) = law.D(0, 0) * e;
    S.block(hold(j), xc, 1, nc) += law.C;
    S.middleRows(xc, nc) = law.B * e;
    S.block(xc, xc, nc, nc) += law.A;
    return S;
  }

  // The plant over h ns under the held command; the controllers and holds stay.
  Eigen::MatrixXd advance(SimTime h) {
    auto found = steps_.find(h);
    if (found == steps_.end())
      found =
          steps_.emplace(h, c2d(plant_, simtime_to_seconds(h), DiscretizationMethod::zoh)).first;
    const StateSpace& step = found->second;
    const Eigen::Index n = plant_.states();
    Eigen::MatrixXd S = Eigen::MatrixXd::Identity(size_, size_);
    S.topLeftCorner(n, n) = step.A;
    S.block(0, command_hold(), n, 1) = step.B;
    return S;
  }

 private:
  Eigen::Index hold(std::size_t j) const { return holds_ + static_cast<Eigen::Index>(j); }
  Eigen::Index command_hold() const { return hold(controllers_.size() - 1); }

  const std::vector<SampledController>& controllers_;
  StateSpace plant_;
  std::vector<StateSpace> laws_;
  std::vector<Eigen::Index> law_states_;  // where each law's state starts
  Eigen::Index holds_ = 0, size_ = 0;
  std::map<SimTime, StateSpace> steps_;  // the plant's ZOH model per interval length
};

// The eigenvalues of M without its zero columns: with the zero columns' states last, M is
// [[M_ll, 0], [M_dl, 0]], whose eigenvalues are M_ll's and a 0 for each zero column.
Roots eigenvalues_of_live_states(const Eigen::MatrixXd& M) {
  std::vector<Eigen::Index> live;
  for (Eigen::Index j = 0; j < M.cols(); ++j) {
    if (!M.col(j).isZero(0.0)) live.push_back(j);
  }
  const Eigen::MatrixXd M_ll = M(live, live);
  const Eigen::VectorXcd eig = M_ll.eigenvalues();
  return Roots(eig.data(), eig.data() + eig.size());
}

}  // namespace

MultirateLoopPoles multirate_loop_poles(const LinearLoop& loop) {
  const std::vector<SampledController>& controllers = loop.controllers;
  if (controllers.empty()) return {std::nullopt, "no digital controller"};
  for (const SampledController& c : controllers) {
    if (const std::string why = refusal(c); !why.empty()) return {std::nullopt, why};
  }
  const std::optional<SimTime> T = common_period(controllers);
  if (!T) {
    return {std::nullopt, "the periods' common period spans more than " +
                              number_text(kMaxLiftedTicks) + " ticks of the shortest"};
  }
  const auto command = static_cast<Eigen::Index>(
      std::find(loop.input_names.begin(), loop.input_names.end(), loop.command) -
      loop.input_names.begin());
  LiftedLoop lifted(loop, command);
  Eigen::MatrixXd monodromy = Eigen::MatrixXd::Identity(lifted.size(), lifted.size());
  const std::vector<SimTime> instants = tick_instants(controllers, *T);
  for (std::size_t i = 0; i < instants.size(); ++i) {
    for (std::size_t j = 0; j < controllers.size(); ++j) {
      if (instants[i] % controllers[j].period == 0) monodromy = lifted.tick(j) * monodromy;
    }
    const SimTime next = i + 1 < instants.size() ? instants[i + 1] : *T;
    monodromy = lifted.advance(next - instants[i]) * monodromy;
  }
  return {LoopPoles{eigenvalues_of_live_states(monodromy), true, simtime_to_seconds(*T)}, ""};
}

}  // namespace cosim
