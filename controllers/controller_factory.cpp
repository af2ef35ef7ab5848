#include "controllers/controller_factory.hpp"

#include "controllers/state_feedback.hpp"
#include "controllers/transfer_function_controller.hpp"
#include "engine/error.hpp"

namespace cosim {

namespace {

Eigen::VectorXd to_eigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

ControllerBuild build_state_feedback(YamlMap& p, const Plant& plant) {
  const std::vector<std::string> states = p.strings("states");
  const std::vector<double> K = p.numbers("K");
  if (K.size() != states.size()) {
    p.fail("K", "has " + std::to_string(K.size()) + " gains for " + std::to_string(states.size()) +
                    " states");
  }
  ControllerBuild b;
  for (const std::string& name : states) {
    const auto index = plant.find_state(name);
    if (!index) p.fail("states", "'" + name + "' is not a plant state");
    b.samplers.emplace_back(Sampler::Source::state, *index);
  }
  b.controller = std::make_unique<StateFeedback>(to_eigen(K).transpose(), p.number("kr"));
  return b;
}

ControllerBuild build_transfer_function(YamlMap& p) {
  ControllerBuild b;
  try {
    b.controller = std::make_unique<TransferFunctionController>(to_eigen(p.numbers("num")),
                                                                to_eigen(p.numbers("den")));
  } catch (const InputError& e) {
    p.fail_here(e.what());
  }
  b.samplers.emplace_back(Sampler::Source::measured_output, 0);
  return b;
}

}  // namespace

ControllerBuild make_controller(ControllerSpec spec, const Plant& plant) {
  YamlMap& p = spec.parameters;
  ControllerBuild b;
  if (spec.type == "state_feedback") {
    b = build_state_feedback(p, plant);
  } else if (spec.type == "transfer_function") {
    b = build_transfer_function(p);
  } else {
    p.fail("type", "unknown controller type '" + spec.type +
                       "' (known: state_feedback, transfer_function)");
  }
  p.reject_unknown_keys();
  return b;
}

}  // namespace cosim
