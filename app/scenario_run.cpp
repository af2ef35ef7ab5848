#include "app/scenario_run.hpp"

#include "controllers/controller_factory.hpp"
#include "engine/error.hpp"
#include "models/component_factory.hpp"

namespace cosim {

namespace {

std::unique_ptr<Plant> build_plant(const Scenario& s) {
  auto plant = std::make_unique<Plant>();
  const auto where = [&](const std::string& key, const std::string& what) {
    return InputError(s.file + ": plant." + key + ": " + what);
  };
  for (const ComponentSpec& c : s.plant.components) plant->add(make_component(c));
  for (const auto& [from, to] : s.plant.connections) plant->connect(from, to);
  for (const auto& [input, to] : s.plant.inputs) plant->connect_input(input, to);
  try {
    plant->finalize();
  } catch (const InputError& e) {
    throw where("connections", e.what());
  }
  if (!plant->find_output(s.plant.output)) {
    std::string list;
    for (const auto& n : plant->output_names()) list += (list.empty() ? "" : ", ") + n;
    throw where("output",
                "'" + s.plant.output + "' is not a component output (outputs: " + list + ")");
  }
  return plant;
}

std::vector<double> initial_state(const Scenario& s, const Plant& plant) {
  std::vector<double> x0(plant.state_count(), 0.0);
  for (const auto& [name, value] : s.plant.initial_state) {
    const auto index = plant.find_state(name);
    if (!index) {
      std::string list;
      for (const auto& n : plant.state_names()) list += (list.empty() ? "" : ", ") + n;
      throw InputError(s.file + ": plant.initial_state." + name +
                       ": not a plant state (states: " + list + ")");
    }
    x0[*index] = value;
  }
  return x0;
}

}  // namespace

ScenarioRun::ScenarioRun(Scenario scenario) : scenario_(std::move(scenario)) {
  const Scenario& s = scenario_;
  plant_ = build_plant(s);
  sensor_ = std::make_unique<Sensor>(SensorParameters{s.sensor_noise.signal, s.sensor_noise.std,
                                                      s.sensor_noise.seed, s.quantization_step});
  SimulationOptions options;
  options.duration = seconds_to_simtime(s.duration_s);
  options.log_period = seconds_to_simtime(s.log_period_s);
  if (options.log_period <= 0) throw InputError(s.file + ": log_period: below 1 ns");
  options.integrator = s.solver;
  simulator_ = std::make_unique<Simulator>(*plant_, initial_state(s, *plant_), options);
  simulator_->set_reference(s.setpoint);
  simulator_->set_output(*plant_->find_output(s.plant.output), sensor_.get());
  for (const auto& [input, signal] : s.input_disturbances) {
    simulator_->add_input_signal(*plant_->find_input(input), signal);
  }
  if (s.controller) {
    const ControllerSpec& c = *s.controller;
    const std::size_t command = *plant_->find_input(c.command);
    ControllerBuild b = make_controller(c, *plant_);
    controller_description_ = b.controller->describe();
    controller_description_["period"] = c.period_s;
    const SimTime period = seconds_to_simtime(c.period_s);
    if (period <= 0) throw InputError(s.file + ": controller.period: below 1 ns");
    simulator_->add_control_task({PeriodicTask(period, seconds_to_simtime(c.offset_s)),
                                  seconds_to_simtime(c.delay_s), std::move(b.controller),
                                  std::move(b.samplers), command});
    simulator_->set_command_input(command);
  } else {
    // Open loop: the set-point drives the first plant input directly.
    if (s.plant.inputs.empty()) throw InputError(s.file + ": plant.inputs: no input to drive");
    const std::size_t command = *plant_->find_input(s.plant.inputs.front().first);
    simulator_->add_input_signal(command, s.setpoint);
    simulator_->set_command_input(command);
  }
}

RunStats ScenarioRun::run(std::vector<Observer*> observers) {
  simulator_->add_observer(trace_);
  for (Observer* o : observers) simulator_->add_observer(*o);
  return simulator_->run();
}

}  // namespace cosim
