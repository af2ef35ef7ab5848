#include "analysis/steady_state.hpp"

#include <algorithm>

#include "analysis/lifted_loop.hpp"
#include "cosim/lti/minimal_realization.hpp"

namespace cosim {
namespace {

using Index = Eigen::Index;

// Relative size below which a pivot, a residual or a coupling counts as zero: far above the
// rounding of an elimination on a model of a few dozen states (n eps), far below any gain a
// model means.
constexpr double kRelativeZero = 1e-10;

// 1 / v for each entry, 1 where v is 0 (a row or column of zeros stays as it is).
Eigen::VectorXd inverse_largest(const Eigen::VectorXd& v) {
  return v.unaryExpr([](double x) { return x > 0.0 ? 1.0 / x : 1.0; });
}

// The states that feed something: a column of A among the others, or of C. The others are
// left out, repeatedly, so that a chain of them goes too.
std::vector<Index> resting_states(const StateSpace& m) {
  std::vector<Index> kept(static_cast<std::size_t>(m.A.rows()));
  for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = static_cast<Index>(i);
  for (bool removed = true; removed;) {
    removed = false;
    for (auto j = kept.begin(); j != kept.end(); ++j) {
      const bool feeds =
          std::any_of(kept.begin(), kept.end(), [&](Index i) { return m.A(i, *j) != 0.0; }) ||
          !m.C.col(*j).isZero(0.0);
      if (!feeds) {
        kept.erase(j);
        removed = true;
        break;
      }
    }
  }
  return kept;
}

// The set-point a controller of the spec c follows, when its reference is not another
// controller's output.
const Signal& setpoint_of(const Scenario& s, const ControllerSpec& c) {
  const std::optional<std::size_t> named = setpoint_index(s, c.reference);
  return named ? *s.setpoints[*named].second : *s.setpoint;
}

}  // namespace

Index name_index(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) - names.begin();
}

std::variant<std::vector<RestController>, std::string> rest_controllers(
    const ScenarioRun& run, const std::vector<const ControllerSpec*>& specs,
    const RestTerms& terms) {
  const Scenario& s = run.scenario();
  const LinearLoop& loop = run.linear_loop();
  if (loop.controllers.empty()) {
    RestController c;
    // Analog; else open loop.
    if (loop.controller) c.law = error_feedback_law(*loop.controller);
    c.measured = name_index(loop.output_names, loop.measured);
    c.noise = terms.noise.front();
    const std::optional<double> r = terms.constant(*s.setpoint);
    if (!r) return std::string("the set-point does not end constant");
    c.setpoint = *r;
    c.drives = {name_index(loop.input_names, loop.command)};
    return std::vector<RestController>{c};
  }
  std::vector<RestController> rest;
  for (std::size_t j = 0; j < loop.controllers.size(); ++j) {
    const SampledController& sampled = loop.controllers[j];
    RestController c;
    if (sampled.state_gain) {
      c.K = sampled.state_gain;
      c.kr = sampled.law->reference_gain;
    } else if (auto law = sampled.law ? reference_and_measurement_law(*sampled.law) : std::nullopt;
               law) {
      c.law = std::move(law);
    } else if (terms.assume_lawless_holding && sampled.command_count() == 1) {
      c.assumed_holding = true;
    } else {
      return controller_called(sampled) + " has no linear law";
    }
    c.measured = static_cast<Index>(sampled.measured);
    c.noise = terms.noise[j];
    c.reference = sampled.reference;
    if (!c.reference) {
      const std::optional<double> r = terms.constant(setpoint_of(s, *specs[j]));
      if (!r) return "the set-point of " + controller_called(sampled) + " does not end constant";
      c.setpoint = *r;
    }
    for (const std::string& input : sampled.drives)
      c.drives.push_back(name_index(loop.input_names, input));
    if (sampled.law) c.u_min = sampled.law->u_min, c.u_max = sampled.law->u_max;
    rest.push_back(std::move(c));
  }
  return rest;
}

SteadyState::SteadyState(const LinearBlock& model, Index y, std::vector<RestController> controllers,
                         Over over)
    : controllers_(std::move(controllers)), plant_(solved_plant(model, y, over)) {}

std::optional<SteadyState::Rest> SteadyState::solve(const Eigen::VectorXd& w) const {
  const StateSpace& P = plant_;
  const Index nx = P.A.rows();
  Index size = nx;
  std::vector<Index> law_at, u_at;
  for (const RestController& c : controllers_) {
    law_at.push_back(size);
    if (c.law) size += c.law->states();
  }
  for (const RestController& c : controllers_) {
    u_at.push_back(size);
    size += c.commands();
  }
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(size, size);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(size);
  Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(size);

  M.topLeftCorner(nx, nx) = P.A;
  b.head(nx) = -P.B * w;
  g.head(nx) = P.C.row(kOutput);
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    for (std::size_t i = 0; i < controllers_[j].drives.size(); ++i) {
      const Index slot = u_at[j] + static_cast<Index>(i);
      const Index input = controllers_[j].drives[i];
      M.block(0, slot, nx, 1) = P.B.col(input);
      g(slot) = P.D(kOutput, input);
    }
  }
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    const RestController& c = controllers_[j];
    const Index ui = u_at[j];
    const double reference = c.reference ? 0.0 : c.setpoint;
    if (c.open_loop()) {  // u = r
      M(ui, ui) = 1.0;
      b(ui) = reference;
      continue;
    }
    if (c.K) {
      // u_i + K_i x - kr_i reference = 0
      for (Index i = 0; i < c.K->rows(); ++i) {
        M.block(ui + i, 0, 1, nx) = P.C.row(gain_row_[j] + i);
        M(ui + i, ui + i) = 1.0;
        if (c.reference) M(ui + i, u_at[*c.reference]) -= c.kr[i];
        b(ui + i) = c.kr[i] * reference;
      }
      continue;
    }
    // The measurement m = m0 + Y z (Y = C_m x + D_mu u) and the reference rho = rho0 + R z
    // (R on the outer controller's u).
    const Index measured = measured_row(j);
    const double m0 = c.noise + P.D.row(measured).dot(w);
    const Eigen::RowVectorXd Y = row_over(P.C.row(measured), P.D.row(measured), u_at, size);
    Eigen::RowVectorXd R = Eigen::RowVectorXd::Zero(size);
    if (c.reference) R(u_at[*c.reference]) = 1.0;
    if (c.assumed_holding) {  // m = rho
      M.row(ui) = Y - R;
      b(ui) = reference - m0;
      continue;
    }
    const StateSpace& C = *c.law;
    const Index xc = law_at[j], nc = C.states();
    // At rest: x_c = A_c x_c + B_r rho + B_m m in z, 0 = A_c x_c + B_r rho + B_m m in s.
    M.block(xc, xc, nc, nc) = C.A;
    if (C.is_discrete()) M.block(xc, xc, nc, nc).diagonal().array() -= 1.0;
    M.middleRows(xc, nc) += C.B.col(0) * R + C.B.col(1) * Y;
    b.segment(xc, nc) = -(C.B.col(0) * reference + C.B.col(1) * m0);
    // u_i - C_c,i x_c - D_r,i rho - D_m,i m = 0, a row per command
    for (Index i = 0; i < C.outputs(); ++i) {
      M.row(ui + i) -= C.D(i, 0) * R + C.D(i, 1) * Y;
      M.block(ui + i, xc, 1, nc) -= C.C.row(i);
      M(ui + i, ui + i) += 1.0;
      b(ui + i) = C.D(i, 0) * reference + C.D(i, 1) * m0;
    }
  }
  const double y_offset = P.D.row(kOutput).dot(w);

  // Equilibrated (rows, then columns, to largest entry 1), so that the rank decision does
  // not mistake a controller row (entries ~1) for zero beside a plant row (1 / J ~ 1e6):
  // R M S z' = R b with z = S z'.
  const Eigen::VectorXd row_scale = inverse_largest(M.rowwise().lpNorm<Eigen::Infinity>());
  const Eigen::MatrixXd RM = row_scale.asDiagonal() * M;
  const Eigen::VectorXd column_scale =
      inverse_largest(RM.colwise().lpNorm<Eigen::Infinity>().transpose());
  const Eigen::MatrixXd scaled = RM * column_scale.asDiagonal();
  const Eigen::VectorXd scaled_b = row_scale.asDiagonal() * b;
  const Eigen::RowVectorXd scaled_g = g * column_scale.asDiagonal();

  Eigen::FullPivLU<Eigen::MatrixXd> lu(scaled);
  lu.setThreshold(kRelativeZero);
  const Eigen::VectorXd z = lu.solve(scaled_b);
  const double residual = (scaled * z - scaled_b).norm();
  if (!(residual <= kRelativeZero * (scaled.norm() * z.norm() + scaled_b.norm()))) {
    return std::nullopt;  // no state is at rest for these inputs (an integrator driven)
  }
  if (!lu.isInvertible()) {
    const Eigen::MatrixXd free = lu.kernel();
    if (!((scaled_g * free).norm() <= kRelativeZero * scaled_g.norm() * free.norm())) {
      return std::nullopt;  // y moves along a state the loop leaves free
    }
  }
  const Index commands = size - (u_at.empty() ? size : u_at.front());
  return Rest{scaled_g.dot(z) + y_offset,
              column_scale.tail(commands).cwiseProduct(z.tail(commands)),
              column_scale.head(nx).cwiseProduct(z.head(nx)), lu.isInvertible()};
}

// A row over z from a measurement's rows over the plant's states (c) and inputs (d): c on
// x, d's driven columns on their commands.
Eigen::RowVectorXd SteadyState::row_over(const Eigen::RowVectorXd& c, const Eigen::RowVectorXd& d,
                                         const std::vector<Index>& u_at, Index size) const {
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(size);
  row.head(c.size()) = c;
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    for (std::size_t i = 0; i < controllers_[j].drives.size(); ++i) {
      row(u_at[j] + static_cast<Index>(i)) = d(controllers_[j].drives[i]);
    }
  }
  return row;
}

StateSpace SteadyState::solved_plant(const LinearBlock& P, Index y, Over over) {
  Index rows = 1 + std::ssize(controllers_);
  for (const RestController& c : controllers_) {
    gain_row_.push_back(rows);
    if (c.K) rows += c.K->rows();
  }
  StateSpace outputs{P.A, P.B, Eigen::MatrixXd(rows, P.A.cols()),
                     Eigen::MatrixXd::Zero(rows, P.B.cols())};
  outputs.C.row(kOutput) = P.C.row(y);
  outputs.D.row(kOutput) = P.D.row(y);
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    const RestController& c = controllers_[j];
    outputs.C.row(measured_row(j)) = P.C.row(c.measured);
    outputs.D.row(measured_row(j)) = P.D.row(c.measured);
    if (c.K) outputs.C.middleRows(gain_row_[j], c.K->rows()) = *c.K;
  }
  if (over == Over::seen_modes) return minimal_realization(outputs);
  states_ = resting_states(outputs);
  return {outputs.A(states_, states_), outputs.B(states_, Eigen::all),
          outputs.C(Eigen::all, states_), outputs.D};
}

}  // namespace cosim
