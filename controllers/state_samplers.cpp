#include <algorithm>

#include "cosim/controllers/controller_registry.hpp"

namespace cosim {

std::vector<Sampler> state_samplers(ParameterMap& p, std::string_view key,
                                    const std::vector<std::string>& plant_states) {
  const std::vector<std::string> states = p.strings(key);
  std::vector<Sampler> samplers;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto it = std::find(plant_states.begin(), plant_states.end(), states[i]);
    if (it == plant_states.end()) p.fail(key, "'" + states[i] + "' is not a plant state");
    if (std::find(states.begin(), states.begin() + static_cast<std::ptrdiff_t>(i), states[i]) !=
        states.begin() + static_cast<std::ptrdiff_t>(i)) {
      p.fail(key, "'" + states[i] + "' is listed twice");
    }
    samplers.emplace_back(Sampler::Source::state,
                          static_cast<std::size_t>(it - plant_states.begin()));
  }
  return samplers;
}

}  // namespace cosim
