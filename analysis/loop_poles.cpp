#include "cosim/analysis/loop_poles.hpp"

#include <algorithm>
#include <utility>

#include "cosim/analysis/loop_gain.hpp"
#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/minimal_realization.hpp"

namespace cosim {

double LoopPoles::largest_magnitude() const {
  double m = 0.0;
  for (const auto& p : poles) m = std::max(m, std::abs(p));
  return m;
}

bool LoopPoles::stable() const {
  if (!growing_hidden.empty()) return false;
  if (discrete) return largest_magnitude() < 1.0;
  return std::all_of(poles.begin(), poles.end(), [](const auto& p) { return p.real() < 0.0; });
}

std::string LoopPoles::verdict() const {
  const auto rank = [&](const std::complex<double>& p) {
    return discrete ? std::abs(p) : p.real();
  };
  const auto largest = [&](const Roots& roots) {
    return *std::max_element(roots.begin(), roots.end(),
                             [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  };
  const auto measure = [&](const std::complex<double>& p) {
    return discrete ? "|z| = " + number_text(std::abs(p)) : "Re s = " + number_text(p.real());
  };
  if (!growing_hidden.empty()) {
    const std::complex<double> m = largest(growing_hidden);
    return "closed loop UNSTABLE (the plant's mode at " + std::string(discrete ? "z" : "s") +
           " = " + number_text(m) + ", " + measure(m) +
           ", is one the loop cannot move or cannot see: no controller of this loop "
           "stabilizes it)";
  }
  const std::complex<double> p = largest(poles);
  if (stable()) return "closed loop stable (largest " + measure(p) + ")";
  return "closed loop UNSTABLE (pole " + number_text(p) + ", " + measure(p) + ")";
}

nlohmann::json LoopPoles::to_json() const {
  // Roots as {"re": [...], "im": [...]}.
  const auto parts = [](const Roots& roots) {
    nlohmann::json re = nlohmann::json::array(), im = nlohmann::json::array();
    for (const auto& r : roots) {
      re.push_back(r.real());
      im.push_back(r.imag());
    }
    return nlohmann::json{{"re", re}, {"im", im}};
  };
  nlohmann::json j = parts(poles);
  j["plane"] = discrete ? "z" : "s";
  j["period"] = period_s;
  j["largest_magnitude"] = largest_magnitude();
  j["growing_hidden_modes"] = parts(growing_hidden);
  j["stable"] = stable();
  return j;
}

LoopPoles state_feedback_loop_poles(const StateSpace& discrete_plant, const Eigen::RowVectorXd& K) {
  const Eigen::MatrixXd closed = discrete_plant.A - discrete_plant.B * K;
  const Eigen::VectorXcd eig = closed.eigenvalues();
  return {Roots(eig.data(), eig.data() + eig.size()), true, discrete_plant.period_s};
}

LoopPoles unity_feedback_loop_poles(const TransferFunction& controller,
                                    const TransferFunction& plant) {
  const Eigen::VectorXd characteristic =
      poly_add(poly_multiply(controller.den, plant.den), poly_multiply(controller.num, plant.num));
  return {poly_roots(characteristic), controller.is_discrete(), controller.period_s};
}

std::optional<LoopPoles> loop_poles(const ScenarioRun& run) {
  if (const DiscreteScenario* d = run.discrete()) {
    if (!d->controller()) return std::nullopt;
    return unity_feedback_loop_poles(*d->controller(), d->plant());
  }
  const LinearLoop& loop = run.linear_loop();
  if (loop.lifted()) return multirate_loop_poles(loop).poles;
  if (loop.closed_loop && loop.zoh) {
    const Eigen::VectorXcd eig = loop.closed_loop->eigenvalues();
    return LoopPoles{Roots(eig.data(), eig.data() + eig.size()), true, loop.zoh->period_s};
  }
  if (loop.feedback_gain && loop.zoh)
    return state_feedback_loop_poles(*loop.zoh,
                                     sampled_feedback_gain(*loop.feedback_gain, *loop.zoh));
  // C P over P's minimal realization: its growing hidden modes are kept apart.
  const auto around = [&](const StateSpace& plant) {
    MinimalSplit split = minimal_split(plant);
    LoopPoles poles =
        unity_feedback_loop_poles(*loop.controller, to_transfer_function(split.minimal));
    poles.growing_hidden = std::move(split.growing);
    return poles;
  };
  if (loop.controller && loop.zoh) return around(*loop.zoh);
  if (loop.controller) return around(loop.plant);
  return std::nullopt;
}

nlohmann::json controller_report(const ScenarioRun& run) {
  nlohmann::json report = run.controller_description();
  if (const std::optional<LoopPoles> poles = loop_poles(run)) {
    report["closed_loop_poles"] = poles->to_json();
  }
  return report;
}

}  // namespace cosim
