// A scenario built into a runnable simulation: the plant from its components, the
// sensor, the controller and its ports, the set-point and disturbances. Building is
// what `cosim validate` checks; run() is what `cosim run` does.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "controllers/loop_poles.hpp"
#include "engine/memory_log.hpp"
#include "engine/scenario.hpp"
#include "engine/simulator.hpp"
#include "models/sensor.hpp"

namespace cosim {

class ScenarioRun {
 public:
  // Throws InputError (with file, line and key) for anything that cannot be built.
  explicit ScenarioRun(Scenario scenario);

  const Scenario& scenario() const { return scenario_; }
  const Plant& plant() const { return *plant_; }
  // The controller's design as reported in summary.json; null without a controller.
  const nlohmann::json& controller_description() const { return controller_description_; }
  // The closed loop's poles from the linear models, when the controller allows it.
  const std::optional<LoopPoles>& loop_poles() const { return loop_poles_; }

  // Runs once; the observers see every log point (the trace also goes to trace()).
  RunStats run(std::vector<Observer*> observers = {});
  const MemoryLog& trace() const { return trace_; }

 private:
  Scenario scenario_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Sensor> sensor_;
  std::unique_ptr<Simulator> simulator_;
  nlohmann::json controller_description_;
  std::optional<LoopPoles> loop_poles_;
  MemoryLog trace_;
};

}  // namespace cosim
