#include "cosim/controllers/state_feedback.hpp"

#include <cmath>

#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"
#include "cosim/lti/pole_placement.hpp"

namespace cosim {

StateFeedback::StateFeedback(Eigen::RowVectorXd K, double kr) : K_(std::move(K)), kr_(kr) {
  if (K_.size() == 0) throw InputError("state feedback: K is empty");
  if (!K_.allFinite() || !std::isfinite(kr_))
    throw InputError("state feedback: K and kr must be finite");
}

double StateFeedback::update(double reference, std::span<const double> states) {
  const Eigen::Map<const Eigen::VectorXd> x(states.data(), K_.size());
  return -K_.dot(x) + kr_ * reference;
}

nlohmann::json StateFeedback::describe() const {
  return {{"type", "state_feedback"}, {"K", to_vector(K_.transpose())}, {"kr", kr_}};
}

namespace {

// The z-plane poles of a design: `poles` as given, or `poles_s` mapped by z = exp(s T) so
// that the loop keeps its speed when the period changes.
Roots desired_poles(ParameterMap& p, double period_s) {
  const bool in_z = p.has("poles");
  if (in_z == p.has("poles_s")) p.fail_here("give exactly one of K, poles (z) and poles_s (s)");
  Roots poles;
  for (const std::complex<double> v : p.complex_numbers(in_z ? "poles" : "poles_s")) {
    poles.push_back(in_z ? v : std::exp(v * period_s));
  }
  p.allow(in_z ? "poles_s" : "poles");
  return poles;
}

}  // namespace

ControllerBuild make_state_feedback(ControllerContext& context) {
  ParameterMap& p = context.parameters;
  const std::vector<std::string>& plant_states = context.plant.state_names;
  const std::vector<std::string> states = p.strings("states");
  ControllerBuild b;
  b.samplers = state_samplers(p, "states", plant_states);
  const ParameterNode& kr_node = p.node("kr");
  const bool kr_auto = kr_node.is_scalar() && kr_node.text() == "auto";
  const std::optional<double> kr = kr_auto ? std::nullopt : std::optional(p.number("kr"));

  if (p.has("K")) {
    const std::vector<double> K = p.numbers("K");
    if (K.size() != states.size()) {
      p.fail("K", "has " + std::to_string(K.size()) + " gains for " +
                      std::to_string(states.size()) + " states");
    }
    if (!kr) p.fail("kr", "auto needs a design (poles or poles_s), not given gains K");
    p.allow("poles");
    p.allow("poles_s");
    b.controller = std::make_unique<StateFeedback>(to_eigen(K).transpose(), *kr);
    return b;
  }
  p.allow("K");
  if (states.size() != plant_states.size()) {
    p.fail("states", "a pole-placement design feeds back every plant state: list all " +
                         std::to_string(plant_states.size()));
  }
  const StateSpace& zoh = context.plant.discrete;
  Roots requested;
  Eigen::RowVectorXd K_plant;
  double reference_gain_value = 0.0;
  try {
    requested = desired_poles(p, context.period_s);
    K_plant = place(zoh.A, zoh.B, requested);
    reference_gain_value = kr ? *kr : reference_gain(zoh, K_plant);
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind(p.file(), 0) == 0) throw;
    p.fail_here(e.what());
  }
  // The design is in the plant's state order; the controller samples in the listed order.
  Eigen::RowVectorXd K(static_cast<Eigen::Index>(states.size()));
  for (std::size_t i = 0; i < states.size(); ++i) {
    K[static_cast<Eigen::Index>(i)] = K_plant[static_cast<Eigen::Index>(b.samplers[i].index())];
  }
  b.controller = std::make_unique<StateFeedback>(K, reference_gain_value);
  // The requested z-plane poles, for the figures that mark them next to the achieved ones.
  nlohmann::json re = nlohmann::json::array(), im = nlohmann::json::array();
  for (const auto& z : requested) {
    re.push_back(z.real());
    im.push_back(z.imag());
  }
  b.design = {{"method", "pole placement on the ZOH model"},
              {"states", states},
              {"requested_poles", {{"re", re}, {"im", im}}}};
  return b;
}

}  // namespace cosim
