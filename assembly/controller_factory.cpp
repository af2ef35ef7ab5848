#include "cosim/assembly/controller_factory.hpp"

#include <cmath>

#include "cosim/assembly/continuous_controller.hpp"
#include "cosim/controllers/pid_controller.hpp"
#include "cosim/controllers/plant_model.hpp"
#include "cosim/controllers/state_feedback.hpp"
#include "cosim/controllers/state_feedback_design.hpp"
#include "cosim/controllers/transfer_function_controller.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"
#include "cosim/lti/cancel_common_roots.hpp"
#include "cosim/lti/discretize.hpp"

namespace cosim {

namespace {

// The plant as the loop sees it: the transfer function from the command to the output with
// the modes that the output does not see (or the command does not move) cancelled, e.g. a
// rotor angle that integrates the speed of a speed loop. They are modes of the plant, not
// of the loop, and would otherwise show as a loop pole at s = 0 / z = 1.
TransferFunction loop_plant(const StateSpace& plant_siso) {
  return cancel_common_roots(to_transfer_function(plant_siso)).reduced;
}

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

ControllerBuild build_state_feedback(ParameterMap& p, const ControllerSpec& spec,
                                     const Plant& plant, std::size_t command_input,
                                     std::size_t output) {
  const std::vector<std::string> states = p.strings("states");
  ControllerBuild b;
  std::vector<std::size_t> plant_index;
  for (const std::string& name : states) {
    const auto index = plant.find_state(name);
    if (!index) p.fail("states", "'" + name + "' is not a plant state");
    plant_index.push_back(*index);
    b.samplers.emplace_back(Sampler::Source::state, *index);
  }
  const YAML::Node kr_node = p.node("kr");
  const bool kr_auto = kr_node.IsScalar() && kr_node.Scalar() == "auto";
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
    if (states.size() == plant.state_count()) {
      Eigen::RowVectorXd K_plant(static_cast<Eigen::Index>(K.size()));
      for (std::size_t i = 0; i < K.size(); ++i) {
        K_plant[static_cast<Eigen::Index>(plant_index[i])] = K[i];
      }
      const StateSpace zoh = c2d(siso_plant_model(plant, command_input, output), spec.period_s,
                                 DiscretizationMethod::zoh);
      b.loop = state_feedback_loop_poles(zoh, K_plant);
    }
    return b;
  }
  p.allow("K");
  if (states.size() != plant.state_count()) {
    p.fail("states", "a pole-placement design feeds back every plant state: list all " +
                         std::to_string(plant.state_count()));
  }
  StateFeedbackDesign d;
  Roots requested;
  try {
    requested = desired_poles(p, spec.period_s);
    d = design_state_feedback(siso_plant_model(plant, command_input, output), spec.period_s,
                              requested, kr);
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind(p.file(), 0) == 0) throw;
    p.fail_here(e.what());
  }
  // The design is in the plant's state order; the controller samples in the listed order.
  Eigen::RowVectorXd K(static_cast<Eigen::Index>(states.size()));
  for (std::size_t i = 0; i < states.size(); ++i) {
    K[static_cast<Eigen::Index>(i)] = d.K[static_cast<Eigen::Index>(plant_index[i])];
  }
  b.controller = std::make_unique<StateFeedback>(K, d.kr);
  b.loop = state_feedback_loop_poles(d.zoh_plant, d.K);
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

ControllerBuild build_transfer_function(ParameterMap& p, Eigen::VectorXd num, Eigen::VectorXd den) {
  ControllerBuild b;
  try {
    b.controller = std::make_unique<TransferFunctionController>(std::move(num), std::move(den));
  } catch (const InputError& e) {
    p.fail_here(e.what());
  }
  b.samplers.emplace_back(Sampler::Source::measured_output, 0);
  return b;
}

TransferFunction zoh_plant_tf(const Plant& plant, std::size_t command_input, std::size_t output,
                              double period_s) {
  return loop_plant(
      c2d(siso_plant_model(plant, command_input, output), period_s, DiscretizationMethod::zoh));
}

ControllerBuild build_continuous(ParameterMap& p, const ControllerSpec& spec) {
  const ContinuousControllerSpec c = parse_continuous_controller(p);
  if (!c.method) throw Error("the analog baseline is not a discrete controller");
  TransferFunction cz;
  try {
    cz = c2d(c.c_of_s, spec.period_s, *c.method, c.prewarp_rad_s);
  } catch (const InputError& e) {
    p.fail("discretize", e.what());
  }
  ControllerBuild b = build_transfer_function(p, cz.num, cz.den);
  b.c_of_z = cz;
  b.design = {{"method", std::string(to_string(*c.method))},
              {"c_of_s", {{"num", to_vector(c.c_of_s.num)}, {"den", to_vector(c.c_of_s.den)}}}};
  if (c.prewarp_rad_s > 0.0) b.design["prewarp"] = c.prewarp_rad_s;
  return b;
}

// Parameter errors of the PID itself (Tf with Kd, the limits, impulse on the derivative)
// are reported at the controller mapping; `loop` is the unlimited linear loop.
ControllerBuild build_pid(ParameterMap& p, const ControllerSpec& spec) {
  PidParameters pid;
  pid.Kp = p.number("Kp");
  pid.Ki = p.number_or("Ki", 0.0);
  pid.Kd = p.number_or("Kd", 0.0);
  if (p.has("Tf")) pid.Tf_s = p.positive_number("Tf");
  p.allow("Tf");
  pid.u_min = p.number_or("u_min", pid.u_min);
  pid.u_max = p.number_or("u_max", pid.u_max);
  const DiscretizeKey d = parse_discretize_key(p, false);
  pid.method = *d.method;
  pid.prewarp_rad_s = d.prewarp_rad_s;
  pid.period_s = spec.period_s;
  std::unique_ptr<PidController> controller;
  try {
    controller = std::make_unique<PidController>(pid);
  } catch (const InputError& e) {
    p.fail_here(e.what());
  }
  ControllerBuild b;
  b.c_of_z = controller->transfer_function();
  b.controller = std::move(controller);
  b.samplers.emplace_back(Sampler::Source::measured_output, 0);
  b.design = {{"method", std::string(to_string(pid.method))}};
  return b;
}

}  // namespace

ControllerBuild make_controller(ControllerSpec spec, const Plant& plant, std::size_t command_input,
                                std::size_t output) {
  ParameterMap& p = spec.parameters;
  ControllerBuild b;
  if (spec.type == "state_feedback") {
    b = build_state_feedback(p, spec, plant, command_input, output);
  } else if (spec.type == "transfer_function") {
    b = build_transfer_function(p, to_eigen(p.numbers("num")), to_eigen(p.numbers("den")));
    b.c_of_z = make_transfer_function(to_eigen(p.numbers("num")), to_eigen(p.numbers("den")),
                                      spec.period_s);
  } else if (spec.type == "continuous") {
    b = build_continuous(p, spec);
  } else if (spec.type == "pid") {
    b = build_pid(p, spec);
  } else {
    p.fail("type", "unknown controller type '" + spec.type +
                       "' (known: state_feedback, transfer_function, continuous, pid)");
  }
  p.reject_unknown_keys();
  if (b.c_of_z) {
    b.loop = unity_feedback_loop_poles(*b.c_of_z,
                                       zoh_plant_tf(plant, command_input, output, spec.period_s));
  }
  return b;
}

std::optional<TransferFunction> analog_controller(const ControllerSpec& spec) {
  if (spec.type != "continuous") return std::nullopt;
  ParameterMap p = spec.parameters;
  const ContinuousControllerSpec c = parse_continuous_controller(p);
  if (c.method) return std::nullopt;
  p.reject_unknown_keys();
  return c.c_of_s;
}

LoopPoles analog_loop_poles(const TransferFunction& c_of_s, const StateSpace& plant_siso) {
  return unity_feedback_loop_poles(c_of_s, loop_plant(plant_siso));
}

}  // namespace cosim
