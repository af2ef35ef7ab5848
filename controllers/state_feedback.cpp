#include "cosim/controllers/state_feedback.hpp"

#include <algorithm>
#include <cmath>

#include "cosim/controllers/observer_feedback.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/parameter_matrix.hpp"
#include "cosim/lti/pole_placement.hpp"
#include "gains_json.hpp"
#include "roots_json.hpp"

namespace cosim {

StateFeedback::StateFeedback(Eigen::RowVectorXd K, double kr)
    : StateFeedback(Eigen::MatrixXd(K), Eigen::VectorXd::Constant(1, kr)) {}

StateFeedback::StateFeedback(Eigen::MatrixXd K, Eigen::VectorXd kr)
    : K_(std::move(K)), kr_(std::move(kr)) {
  if (K_.size() == 0) throw InputError("state feedback: K is empty");
  if (kr_.size() != K_.rows()) {
    throw InputError("state feedback: " + std::to_string(kr_.size()) + " kr for " +
                     std::to_string(K_.rows()) + " commands");
  }
  if (!K_.allFinite() || !kr_.allFinite())
    throw InputError("state feedback: K and kr must be finite");
}

double StateFeedback::update(double reference, std::span<const double> states) {
  const Eigen::Map<const Eigen::VectorXd> x(states.data(), K_.cols());
  return -K_.row(0).dot(x) + kr_[0] * reference;
}

void StateFeedback::update_commands(double reference, std::span<const double> states,
                                    std::span<double> commands) {
  const Eigen::Map<const Eigen::VectorXd> x(states.data(), K_.cols());
  for (Eigen::Index i = 0; i < K_.rows(); ++i) {
    commands[static_cast<std::size_t>(i)] = -K_.row(i).dot(x) + kr_[i] * reference;
  }
}

nlohmann::json StateFeedback::describe() const {
  nlohmann::json d{{"type", "state_feedback"}};
  write_gains(d, K_, kr_);
  return d;
}

std::optional<ControlLaw> StateFeedback::control_law() const {
  return ControlLaw{{}, Eigen::MatrixXd(K_), kr_};
}

namespace {

// Fails unless exactly one of `gains` (the key that gives them: "K", "L"), poles and
// poles_s is written.
void require_one_of(ParameterMap& p, const std::string& gains) {
  if (int{p.has(gains)} + int{p.has("poles")} + int{p.has("poles_s")} != 1) {
    p.fail_here("give exactly one of " + gains + ", poles (z) and poles_s (s)");
  }
}

// The gains `key` gives, one per listed state.
std::vector<double> gains_for(ParameterMap& p, const char* key, std::size_t states) {
  std::vector<double> gains = p.numbers(key);
  if (gains.size() != states) {
    p.fail(key, "has " + std::to_string(gains.size()) + " gains for " + std::to_string(states) +
                    " states");
  }
  return gains;
}

// The z-plane poles of a design: `poles` as given, or `poles_s` mapped by z = exp(s T) so
// that the loop keeps its speed when the period changes.
Roots desired_poles(ParameterMap& p, double period_s) {
  const bool in_z = p.has("poles");
  Roots poles;
  for (const std::complex<double> v : p.complex_numbers(in_z ? "poles" : "poles_s")) {
    poles.push_back(in_z ? v : std::exp(v * period_s));
  }
  p.allow(in_z ? "poles_s" : "poles");
  return poles;
}

// K (a row per command, a column per listed state, in the order of `states`) and kr (one
// per command), given or designed, with the design for reports.
struct Gains {
  Eigen::MatrixXd K;
  Eigen::VectorXd kr;
  nlohmann::json design;
};

Gains state_feedback_gains(ParameterMap& p, const ControllerContext& context,
                           const std::vector<Sampler>& samplers) {
  const std::vector<std::string>& plant_states = context.plant.state_names;
  const std::vector<std::string> states = p.strings("states");
  const ParameterNode& kr_node = p.node("kr");
  const bool kr_auto = kr_node.is_scalar() && kr_node.text() == "auto";
  const double kr = kr_auto ? 0.0 : p.number("kr");  // 0 until designed

  require_one_of(p, "K");
  if (p.has("K")) {
    const std::vector<double> K = gains_for(p, "K", states.size());
    if (kr_auto) p.fail("kr", "auto needs a design (poles or poles_s), not given gains K");
    p.allow("poles");
    p.allow("poles_s");
    return {to_eigen(K).transpose(), Eigen::VectorXd::Constant(1, kr), nullptr};
  }
  p.allow("K");
  if (states.size() != plant_states.size()) {
    p.fail("states", "a pole-placement design feeds back every plant state: list all " +
                         std::to_string(plant_states.size()));
  }
  const StateSpace& zoh = context.design_plant().discrete;
  Roots requested;
  Eigen::RowVectorXd K_plant;
  double reference_gain_value = 0.0;
  try {
    requested = desired_poles(p, context.period_s);
    K_plant = place(zoh.A, zoh.B, requested);
    reference_gain_value = kr_auto ? reference_gain(zoh, K_plant) : kr;
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind(p.file(), 0) == 0) throw;
    p.fail_here(e.what());
  }
  // The design is in the plant's state order; the controller samples in the listed order.
  Eigen::RowVectorXd K(static_cast<Eigen::Index>(states.size()));
  for (std::size_t i = 0; i < states.size(); ++i) {
    K[static_cast<Eigen::Index>(i)] = K_plant[static_cast<Eigen::Index>(samplers[i].index())];
  }
  // The requested z-plane poles, for the figures that mark them next to the achieved ones.
  return {K,
          Eigen::VectorXd::Constant(1, reference_gain_value),
          {{"method", "pole placement on the ZOH model"},
           {"states", states},
           {"requested_poles", roots_json(requested)}}};
}

// The columns of `listed_columns`, one per listed state (a sampler of a plant state), in the
// plant's state order.
Eigen::MatrixXd in_plant_order(const Eigen::MatrixXd& listed_columns,
                               const std::vector<Sampler>& listed) {
  Eigen::MatrixXd m(listed_columns.rows(), listed_columns.cols());
  for (std::size_t i = 0; i < listed.size(); ++i) {
    m.col(static_cast<Eigen::Index>(listed[i].index())) =
        listed_columns.col(static_cast<Eigen::Index>(i));
  }
  return m;
}

// observer.initial_estimate: a mapping state -> value; the states not named start at 0.
Eigen::VectorXd initial_estimate(ParameterMap& m, const std::vector<std::string>& plant_states) {
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(plant_states.size()));
  if (!m.has("initial_estimate")) {
    m.allow("initial_estimate");
    return x0;
  }
  ParameterMap given = m.map("initial_estimate");
  for (const std::string& name : given.keys()) {
    const auto it = std::find(plant_states.begin(), plant_states.end(), name);
    if (it == plant_states.end()) given.fail(name, "'" + name + "' is not a plant state");
    x0[it - plant_states.begin()] = given.number(name);
  }
  return x0;
}

// state_feedback with an `observer`: the gains act on the estimates of every plant state,
// and the controller samples the measured output alone. Its model has an input per command.
ControllerBuild with_observer(ControllerContext& context, const std::vector<Sampler>& listed,
                              const Gains& gains, ControllerBuild b) {
  ParameterMap& p = context.parameters;
  const std::vector<std::string>& plant_states = context.plant.state_names;
  if (listed.size() != plant_states.size()) {
    p.fail("states", "with an observer, K acts on the estimates of every plant state: list all " +
                         std::to_string(plant_states.size()));
  }
  if (context.delay_s != 0.0) {
    p.fail("observer", "needs delay 0: its model holds each command from its tick on");
  }
  ParameterMap m = p.map("observer");
  const std::string form_name = m.optional_string("form").value_or("current");
  if (form_name != "current" && form_name != "predictive") {
    m.fail("form", "unknown form '" + form_name + "' (known: current, predictive)");
  }
  const ObserverForm form =
      form_name == "current" ? ObserverForm::current : ObserverForm::predictive;
  const StateSpace& zoh = context.design_plant().discrete;
  Eigen::VectorXd L;
  nlohmann::json observer_design{{"form", form_name}};
  require_one_of(m, "L");
  if (m.has("L")) {
    const Eigen::RowVectorXd given = to_eigen(gains_for(m, "L", listed.size())).transpose();
    L = in_plant_order(given, listed).transpose();
    m.allow("poles");
    m.allow("poles_s");
  } else {
    m.allow("L");
    try {
      const Roots requested = desired_poles(m, context.period_s);
      L = observer_gain(zoh, form, requested);
      observer_design["method"] = "pole placement on the ZOH model, by duality";
      observer_design["requested_poles"] = roots_json(requested);
    } catch (const InputError& e) {
      if (std::string(e.what()).rfind(m.file(), 0) == 0) throw;
      m.fail_here(e.what());
    }
  }
  const Eigen::VectorXd x0 = initial_estimate(m, plant_states);
  m.reject_unknown_keys();
  const Eigen::MatrixXd K = in_plant_order(gains.K, listed);
  try {
    b.controller = std::make_unique<ObserverFeedback>(zoh, form, L, K, gains.kr, x0, plant_states);
  } catch (const InputError& e) {
    p.fail("observer", e.what());
  }
  b.samplers = {Sampler(Sampler::Source::measured_output, 0)};
  b.design["observer"] = observer_design;
  return b;
}

// state_feedback with several commands: K a matrix given by rows, one per command, and kr
// a list, one per command. A design by poles is refused: over several inputs the poles do
// not fix K.
Gains gains_by_rows(ControllerContext& context, std::size_t states) {
  ParameterMap& p = context.parameters;
  for (const char* key : {"poles", "poles_s"}) {
    if (p.has(key)) {
      p.fail(key,
             "with several commands, give K by rows: the poles do not fix a gain over "
             "several inputs");
    }
  }
  if (!p.has("K")) p.fail_here("give K, a row of gains per command");
  const Eigen::MatrixXd K = parameter_matrix(p, "K", PlainList::row);
  const auto commands = static_cast<Eigen::Index>(context.commands);
  if (K.rows() != commands || K.cols() != static_cast<Eigen::Index>(states)) {
    p.fail("K", "is " + std::to_string(K.rows()) + " x " + std::to_string(K.cols()) + ": " +
                    std::to_string(commands) + " commands x " + std::to_string(states) +
                    " states expected");
  }
  const std::vector<double> kr = p.numbers("kr");
  if (kr.size() != context.commands) {
    p.fail("kr", "has " + std::to_string(kr.size()) + " gains for " +
                     std::to_string(context.commands) + " commands");
  }
  return {K, to_eigen(kr), nullptr};
}

}  // namespace

ControllerBuild make_state_feedback(ControllerContext& context) {
  ParameterMap& p = context.parameters;
  const std::vector<Sampler> listed = state_samplers(p, "states", context.plant.state_names);
  Gains gains = context.commands > 1 ? gains_by_rows(context, listed.size())
                                     : state_feedback_gains(p, context, listed);
  ControllerBuild b;
  b.design = std::move(gains.design);
  if (!p.has("observer")) {
    p.allow("observer");
    b.samplers = listed;
    b.controller = std::make_unique<StateFeedback>(gains.K, gains.kr);
    return b;
  }
  return with_observer(context, listed, gains, std::move(b));
}

}  // namespace cosim
