// A scenario built into a runnable simulation: the plant from its components, the sensor,
// the controller and its ports, the set-point and disturbances, with every type found in
// the registries. Building is what `cosim validate` checks; run() is what `cosim run` does.
#pragma once

#include <algorithm>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cosim/assembly/discrete_scenario.hpp"
#include "cosim/assembly/registries.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/engine/loop_points.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/point_file.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/lti/transfer_function.hpp"
#include "cosim/models/sensor.hpp"

namespace cosim {

// A digital controller of the loop as the lifted analysis of several reads it
// (analysis/multirate_poles.hpp).
struct SampledController {
  std::string name;  // its name in a controllers: list, "" for a single controller:
  SimTime period = 0, offset = 0, delay = 0;
  bool jittered = false;
  bool varying_execution = false;  // its computation time varies from job to job
  // The plant inputs its holds drive (the model's input names), one per command; none when
  // its one output is only another controller's reference (an outer loop of a cascade).
  std::vector<std::string> drives;
  std::optional<ControlLaw> law;
  // A state-feedback law's K over the plant model's states, a row per command, when the
  // controller samples every plant state; none otherwise.
  std::optional<Eigen::MatrixXd> state_gain;
  std::size_t measured = 0;  // the model's output (row of its C and D) that it reads
  // The earlier controller whose held output is its reference; none: the set-point.
  std::optional<std::size_t> reference;
  HoldKind hold = HoldKind::zero_order;  // between its writes
  // The named sensor it reads when that sensor ticks on its own and some of the
  // controller's ticks fall between the sensor's (it then reads the value of the sensor's
  // last tick); none when it samples at its ticks.
  struct SensorTicks {
    std::string name;
    SimTime period = 0, offset = 0;
  };
  std::optional<SensorTicks> sensor_ticks;

  std::size_t command_count() const { return std::max<std::size_t>(1, drives.size()); }
};

// The loop's linear pieces, for the analysis: the plant alone (an analog controller is
// built into the simulated plant, not into this model) and the controller's linear law.
struct LinearLoop {
  std::string command;                   // the plant input the loop drives
  StateSpace plant;                      // continuous, from the command input to the output
  std::vector<std::string> state_names;  // the plant model's states, in its order
  // The plant at the controller period as the digital loop samples it: through the
  // zero-order hold, with the computation delay (lti/delayed_zoh.hpp: the held command
  // u(k-1) is a last state when the delay is not 0), or through the controller's first-order
  // or triangle hold (lti/sample_hold.hpp, u(k-1) a last state too). The analysis's model;
  // the designs see the plain ZOH model. None without a digital controller.
  std::optional<StateSpace> zoh;
  std::optional<TransferFunction> controller;       // C(z), or C(s) when analog, on e = r - y
  std::optional<Eigen::RowVectorXd> feedback_gain;  // K of u = -K x + kr r, plant state order
  // Every digital controller in task order, outer loops first, the last driving command
  // (and any other its own plant input).
  // With several, controller and feedback_gain are empty: no one law is the loop's.
  std::vector<SampledController> controllers;
  LinearBlock model;  // the plant alone over every plant input and output (operating point)
  std::vector<std::string> input_names, output_names;  // model's B columns and C rows
  std::string measured;  // the model's output the sensor reads (y, or its filter's)
  // Every signal the run adds to a plant input other than the command: (model input, signal).
  std::vector<std::pair<std::size_t, SignalPtr>> input_signals;
  double reference_gain = 0.0;  // kr, with feedback_gain
  // An observer-based law's closed loop on the ZOH model (ControlLaw::closed_loop), and its
  // compensator from y to -u (ControlLaw::output_feedback).
  std::optional<Eigen::MatrixXd> closed_loop;
  std::optional<TransferFunction> output_feedback;
  // The controller's output limits (ControlLaw::u_min, u_max): the law holds inside them.
  double u_min = -std::numeric_limits<double>::infinity();
  double u_max = std::numeric_limits<double>::infinity();

  // The loop is analysed lifted (analysis/multirate_poles.hpp): several controllers, or one
  // that reads a sensor between the sensor's ticks or gives several commands, which no
  // single-input model has.
  bool lifted() const {
    return controllers.size() > 1 ||
           (controllers.size() == 1 && (controllers.front().sensor_ticks.has_value() ||
                                        controllers.front().command_count() > 1));
  }
};

class ScenarioRun {
 public:
  // Throws InputError (with file, line and key) for anything that cannot be built.
  explicit ScenarioRun(Scenario scenario, const Registries& registries = default_registries());
  ScenarioRun(const ScenarioRun&) = delete;  // its observers point back at it
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  const Scenario& scenario() const { return scenario_; }
  const Plant& plant() const { return *plant_; }
  // The controller's design as reported in summary.json; null without a controller.
  const nlohmann::json& controller_description() const { return controller_description_; }
  const LinearLoop& linear_loop() const { return linear_loop_; }
  // The discrete plant's models and run; null for a continuous plant (then plant(),
  // linear_loop() are not built and must not be used).
  const DiscreteScenario* discrete() const { return discrete_.get(); }
  // The controller can also run as the analog baseline: its C(s) in continuous time
  // (ControllerBuild::has_analog_baseline). Never for a discrete plant, which has no
  // continuous time to run it in, nor for a controller with jitter or an execution time,
  // which the analog one, without ticks, cannot have.
  bool has_analog_baseline() const { return has_analog_baseline_; }

  // Runs once; the observers see every output point (log points and controller ticks).
  // The run keeps no trace in memory: its output points go to a temporary file, points(),
  // that the metrics read after the run (a MemoryLog observer keeps them in memory).
  RunStats run(std::vector<Observer*> observers = {});
  const OutputPoints& points() const { return points_; }
  // After run(): the points of the loop of the controller `loop`, one a spec names
  // (SpecCheck::loop); throws Error for another name.
  const OutputPoints& loop_points(const std::string& loop) const;
  // The last quarter of the run, where acts_linearly_at_end() looks.
  static constexpr double kLinearTail = 0.25;
  // After run(): true when at every output point of the last kLinearTail of the run the
  // plant acts linearly (Plant::acts_linearly) and every digital controller's held output
  // is strictly inside its limits, so that from there on the run is its linear loop. A
  // continuous plant only.
  bool acts_linearly_at_end() const { return linear_watch_.linear; }

 private:
  Scenario scenario_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Sensor> sensor_;                      // y's
  std::vector<std::unique_ptr<Sensor>> named_sensors_;  // Scenario::sensors'
  // The simulator's sensor task of each of them that ticks on its own (SensorSpec::period_s).
  std::vector<std::optional<std::size_t>> sensor_tasks_;
  std::unique_ptr<Simulator> simulator_;
  nlohmann::json controller_description_;
  LinearLoop linear_loop_;
  bool has_analog_baseline_ = false;
  // Checks Plant::acts_linearly at the output points of the tail as they pass.
  struct LinearWatch final : Observer {
    explicit LinearWatch(const ScenarioRun& of) : run(of) {}
    void begin(const std::vector<std::string>& state_names) override;
    void record(const TraceRow& row) override;
    const ScenarioRun& run;
    double from_s = 0.0;
    bool linear = true;
    std::vector<double> inputs;  // scratch, one per plant input
    // With the held outputs in the trace (several controllers, or several commands): each
    // one's column of TraceRow::x, its limits and the plant input it drives, if any.
    struct HeldColumn {
      std::size_t column;
      double u_min, u_max;
      std::optional<std::size_t> input;
    };
    std::vector<HeldColumn> held;
  };
  PointFile points_;
  std::vector<std::unique_ptr<LoopPoints>> loop_points_;  // one per loop the specs name
  LinearWatch linear_watch_{*this};
  std::unique_ptr<DiscreteScenario> discrete_;
  // What drives the plant's inputs: the signals the simulator adds, and a digital
  // controller's held command.
  std::vector<std::pair<std::size_t, SignalPtr>> input_signals_;
  std::optional<std::size_t> held_command_input_;
};

}  // namespace cosim
