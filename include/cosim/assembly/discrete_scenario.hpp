// A scenario with a discrete plant built into its models and its sample-by-sample run: the
// plant's transfer function P(z) (and its state-space model when given so), the controller
// from the registry of controller types (designed on P(z)), and the Simulator that `cosim run`
// and `compare` execute.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/controllers/controller_registry.hpp"
#include "cosim/engine/discrete_controller.hpp"
#include "cosim/engine/discrete_plant.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

class DiscreteScenario {
 public:
  // s.discrete_plant must be set. Throws InputError (file, line, key, reason) for a model
  // that is improper or non-causal, a bad controller and a loop that cannot be closed.
  DiscreteScenario(const Scenario& s, const ControllerRegistry& controllers);

  double period_s() const { return period_s_; }
  std::int64_t samples() const { return samples_; }  // k = 0 .. samples - 1
  const TransferFunction& plant() const { return plant_tf_; }
  const std::optional<StateSpace>& plant_state_space() const { return plant_ss_; }
  // C(z) of the controller's linear law on e = r - y; none without a controller.
  const std::optional<TransferFunction>& controller() const { return controller_tf_; }
  const nlohmann::json& controller_description() const { return description_; }

  RunStats run(const std::vector<Observer*>& observers) {
    for (Observer* o : observers) loop_->add_observer(*o);
    return loop_->run();
  }

 private:
  double period_s_;
  std::int64_t samples_;
  TransferFunction plant_tf_;
  std::optional<StateSpace> plant_ss_;
  std::optional<TransferFunction> controller_tf_;
  nlohmann::json description_;
  std::unique_ptr<DiscretePlant> plant_;
  std::unique_ptr<Simulator> loop_;
};

}  // namespace cosim
