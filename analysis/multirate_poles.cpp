#include "cosim/analysis/multirate_poles.hpp"

#include <algorithm>
#include <complex>
#include <limits>
#include <numeric>

#include "analysis/lifted_loop.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

// The controllers' and their sensors' periods.
std::vector<SimTime> tick_periods(const std::vector<SampledController>& controllers) {
  std::vector<SimTime> periods;
  for (const SampledController& c : controllers) {
    periods.push_back(c.period);
    if (c.sensor_ticks) periods.push_back(c.sensor_ticks->period);
  }
  return periods;
}

// The eigenvalues of M without its zero columns: with the zero columns' states last, M is
// [[M_ll, 0], [M_dl, 0]], whose eigenvalues are M_ll's and a 0 for each zero column. One
// within n eps |M_ll| of 0 is 0 to working precision (a hold overwritten within the
// period leaves one), and is given as 0.
Roots eigenvalues_of_live_states(const Eigen::MatrixXd& M) {
  std::vector<Eigen::Index> live;
  for (Eigen::Index j = 0; j < M.cols(); ++j) {
    if (!M.col(j).isZero(0.0)) live.push_back(j);
  }
  const Eigen::MatrixXd M_ll = M(live, live);
  const Eigen::VectorXcd eig = M_ll.eigenvalues();
  const double rounding =
      static_cast<double>(M_ll.rows()) * std::numeric_limits<double>::epsilon() * M_ll.norm();
  Roots roots;
  for (const std::complex<double>& z : eig) roots.push_back(std::abs(z) <= rounding ? 0.0 : z);
  return roots;
}

}  // namespace

std::optional<SimTime> common_period(std::span<const SimTime> periods) {
  const SimTime shortest = *std::min_element(periods.begin(), periods.end());
  SimTime T = 1;
  for (const SimTime period : periods) {
    const SimTime factor = period / std::gcd(T, period);
    if (static_cast<double>(T) * static_cast<double>(factor) >
        kMaxLiftedTicks * static_cast<double>(shortest)) {
      return std::nullopt;
    }
    T *= factor;
  }
  return T;
}

MultirateLoopPoles multirate_loop_poles(const LinearLoop& loop) {
  const std::vector<SampledController>& controllers = loop.controllers;
  if (controllers.empty()) return {std::nullopt, "no digital controller"};
  for (const SampledController& c : controllers) {
    if (const std::string why = lifting_refusal(c); !why.empty()) return {std::nullopt, why};
  }
  const std::optional<SimTime> T = common_period(tick_periods(controllers));
  if (!T) {
    return {std::nullopt, "the periods' common period spans more than " +
                              number_text(kMaxLiftedTicks) + " ticks of the shortest"};
  }
  LiftedLoop lifted(loop);
  const Eigen::MatrixXd monodromy =
      lifted.across(0, *T, std::vector<bool>(controllers.size(), true));
  const double period_s = simtime_to_seconds(*T);
  Roots hidden;  // over the common period, z = e^(s T)
  for (const std::complex<double>& s : lifted.growing_hidden_modes()) {
    hidden.push_back(std::exp(s * period_s));
  }
  return {LoopPoles{eigenvalues_of_live_states(monodromy), true, period_s, hidden}, ""};
}

}  // namespace cosim
