// The hybrid simulation loop (docs/timing.md): a plant, discrete controllers at their own
// ticks, holds in between (zero-order, or first-order or triangle: set_task_hold). At each
// event time t, in this order: apply scenario events (delayed hold writes, signal jumps, the state
// jumps x += area * B(:, input) of impulse inputs, a discrete plant's move to its sample at t);
// sample the plant (the value just before t; the state is continuous but for impulses); run the
// controllers that are due; write their commands to the holds (at t, or at t + delay); notify the
// observers; move the plant on to the next event. The plant is of one of two kinds:
//  - continuous (Plant): a PlantStepper moves it to the next event, re-initialised only
//    when a held value, an input signal or the state jumped; log points in between are not
//    events, so the log period never changes the path or what the controllers see. The
//    stepper is CVODE (the stop time set at the event, log rows from its interpolating
//    polynomial) or, for a linear time-invariant plant whose inputs are all piecewise
//    constant between events, the exact matrix exponential (stepper_choice());
//  - discrete (DiscretePlant, run as a DiscretePlantTask): it has no continuous states, so
//    no CVODE is created. At each of its ticks k T, each a log point, it moves to sample k
//    with the input it took at the tick before, gives y(k) for its input at t, and takes
//    u(k) once the holds at t are written; in between it holds its output. A controller
//    closing the loop thus sees y(k) from the plant's past, and a plant with direct
//    feedthrough is refused under one. Signal impulses are Kronecker deltas at its samples.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cosim/engine/cvode_integrator.hpp"
#include "cosim/engine/discrete_controller.hpp"
#include "cosim/engine/discrete_plant.hpp"
#include "cosim/engine/discrete_plant_task.hpp"
#include "cosim/engine/exact_stepper.hpp"
#include "cosim/engine/execution_time.hpp"
#include "cosim/engine/observer.hpp"
#include "cosim/engine/plant.hpp"
#include "cosim/engine/plant_stepper.hpp"
#include "cosim/engine/ports.hpp"
#include "cosim/engine/signal.hpp"
#include "cosim/engine/signal_samples.hpp"
#include "cosim/engine/sim_time.hpp"
#include "cosim/engine/threshold_event.hpp"

namespace cosim {

struct SimulationOptions {
  SimTime duration = 0;    // > 0
  SimTime log_period = 0;  // > 0
  bool log_ticks = false;  // the controller ticks are log points too (TraceRow::logged)
  IntegratorOptions integrator;
};

struct ControlTask {
  PeriodicTask schedule;
  SimTime computation_delay = 0;  // 0 <= delay < period: the hold is written at t + delay
  std::unique_ptr<DiscreteController> controller;
  std::vector<Sampler> samplers;  // one per measurement, in the controller's order
  // The plant input the hold drives; none when the command only sets other tasks'
  // references (the outer loop of a cascade, Simulator::set_task_reference).
  std::optional<std::size_t> command_input;
  // A controller with several commands (DiscreteController::command_count()) drives
  // command_input with the first and these plant inputs with the others, one each.
  std::vector<std::size_t> further_inputs = {};
};

// Which path advances a continuous plant, and why (for the run's summary).
struct SolverChoice {
  bool exact = false;  // else CVODE
  std::string reason;
};

struct RunStats {
  IntegratorStats integrator;
  long controller_ticks = 0;
  long mode_changes = 0;                // plant components' mode changes (Observer::mode_change)
  std::optional<SolverChoice> solver;   // none for a discrete plant
  std::vector<EventCrossings> events;   // one per threshold event, in the order added
  std::optional<EventStop> stopped_by;  // a stop event ended the run before its duration
  std::vector<TaskOverruns> overruns;   // one per control task, in the order added
};

class Simulator final : private OdeSystem, private ForcedLinearSystem, private DenseOutput {
 public:
  // A continuous plant. plant must be finalized; initial_state has one value per plant state.
  Simulator(Plant& plant, std::vector<double> initial_state, SimulationOptions options);
  // A discrete plant, run for the samples k = 0 .. samples - 1 at t = k T (T = period_s,
  // the nominal period that impulses must fall on; the ticks count it in nanoseconds). Its
  // input and output are plant input 0 and plant output 0; the trace's state columns are
  // k and the plant's states. Throws InputError for samples < 1.
  Simulator(DiscretePlant& plant, double period_s, std::int64_t samples);

  // r. With a discrete plant, this and add_input_signal throw InputError for an impulse
  // between two samples.
  void set_reference(SignalPtr reference);
  // y: the plant output that the trace, the metrics and the sensor read. Each control
  // task reads the sensor through its own path (Measurement::path_for_task) at its own
  // ticks; the trace's y_meas is the first task's reading (the sensor's at the log points
  // in open loop).
  void set_output(std::size_t plant_output, Measurement* sensor);
  // The plant output the sensor reads instead of y (an anti-aliasing filter's).
  void set_measured_output(std::size_t plant_output) { measured_output_ = plant_output; }
  // What the trace shows as u: a plant input (the held command, plus any signal added
  // to it) or a plant output (the analog controller's output inside the plant).
  void set_command_input(std::size_t plant_input);
  void set_command_output(std::size_t plant_output);
  // Adds signal(t) to a plant input (a load torque, or the set-point in open loop).
  void add_input_signal(std::size_t plant_input, SignalPtr signal);
  // Returns the task's index. Throws InputError for a bad delay or wiring (a controller
  // with several commands needs a plant input for each, a continuous plant and a zero-order
  // hold), and for a controller around a discrete plant with direct feedthrough (y(k)
  // would need u(k), which is computed from it).
  std::size_t add_control_task(ControlTask task);
  // The reference of `task` is the held command of task `source` instead of the
  // set-point (a cascade: the outer loop's output is the inner loop's set-point). Tasks
  // due at the same instant run in the order they were added, so the source must have
  // been added before the task: the reference the task reads at t is the source's
  // command at t (or, with the source's computation delay, the command it holds then).
  // Throws InputError for an unknown index or a source not added before the task.
  void set_task_reference(std::size_t task, std::size_t source);
  // The reference of `task` is `setpoint` instead of the set-point r (one of several
  // set-points, each loop of a plant with several inputs following its own), read at its
  // ticks. Not for a discrete plant.
  void set_task_setpoint(std::size_t task, SignalPtr setpoint);
  // The hold of `task` (a zero-order hold unless set): a first-order or triangle hold
  // ramps its output between the task's writes over its period (lti/sample_hold.hpp). Not
  // for a discrete plant; call before run().
  void set_task_hold(std::size_t task, HoldKind kind);
  // `task` feeds back the plant output `plant_output` instead of y's measured output
  // through y's sensor: through `sensor` (a path of its own, Measurement::path_for_task(task)),
  // or exactly when sensor is null. Its reading is what its measured-output samplers and its
  // reading column show. Call before run().
  void set_task_feedback(std::size_t task, std::size_t plant_output, Measurement* sensor);
  // A sensor with ticks of its own: at each, it reads the plant output `plant_output`
  // through `sensor` and holds the reading until its next tick, whoever reads it (one
  // measurement path: its draws follow its ticks alone). At an instant where it and
  // controllers tick, it reads first. Returns its index, for set_task_sensor. Not for a
  // discrete plant; call before run().
  std::size_t add_sensor_task(PeriodicTask schedule, std::size_t plant_output, Measurement& sensor);
  // `task`'s reading is the held reading of sensor task `sensor` (NaN before its first
  // tick), what its measured-output samplers and its reading column show, instead of one it
  // takes itself (set_task_feedback). Call before run().
  void set_task_sensor(std::size_t task, std::size_t sensor);
  // The computation of `task`'s jobs takes its computation delay plus a draw of
  // execution.extra, and may outlast the period: the task then skips releases or starts
  // late, per execution.overrun (execution_time.hpp). Not for a discrete plant; call
  // before run().
  void set_task_execution(std::size_t task, ExecutionSpread execution);
  // Every task's held commands as columns after the plant's, in task order (the trace's
  // u.NAME columns); one name per command, given once every task is added.
  void add_command_columns(std::vector<std::string> names);
  // Every task's last reading of the output it feeds back (NaN before its first tick) as a
  // column after the command columns, named names[i] for task i (the trace's y_meas.NAME).
  void add_reading_columns(std::vector<std::string> names);
  // signals[i](t) as a column named names[i] after the reading columns (the trace's
  // r.NAME: the named set-points).
  void add_signal_columns(std::vector<std::string> names, std::vector<SignalPtr> signals);
  // Every sensor task's held reading (NaN before its first tick) as a column after the
  // signal columns, named names[i] for sensor task i (the trace's sensor.NAME). Call
  // after the sensor tasks are added.
  void add_sensor_columns(std::vector<std::string> names);
  // These plant outputs as the last columns, by their names (the scenario's log.outputs).
  // Throws InputError for an index out of range.
  void add_output_columns(std::vector<std::size_t> plant_outputs);
  void add_observer(Observer& observer);
  // A threshold event on a plant output (a continuous plant only, with states): its
  // monitor g = y - level follows the plant's crossing functions. Throws InputError for
  // a discrete plant or an output index out of range.
  void add_threshold_event(ThresholdEvent event);

  // The exact path applies when the plant is linear time-invariant (no linearization
  // notes) and every signal added to a plant input is piecewise constant between its
  // breakpoints, where the run restarts the stepper anyway, and there are no threshold
  // events (the exact path locates no crossings) nor ramped holds on plant inputs. Under solver
  // automatic the exact path is chosen then; under exact, a plant or input it does not apply to
  // throws InputError naming solver.method and why.
  SolverChoice stepper_choice() const;

  // Runs once; throws SimulationError when the integration fails or a command, a state or
  // a discrete plant's y or u is not finite.
  RunStats run();

 private:
  struct TaskState {
    ControlTask task;
    std::vector<Hold> holds;          // one per command; holds[0] is a reader's reference
    std::vector<std::size_t> inputs;  // the plant input each hold drives; empty: none
    std::int64_t next_tick = 0;
    SimTime due = 0;                      // the time of next_tick (with its jitter), computed once
    std::vector<double> measurements;     // scratch, one per sampler
    std::vector<double> commands;         // a tick's, one per hold; until pending_at if delayed
    std::optional<SimTime> pending_at;    // a delayed write of the holds
    std::unique_ptr<Measurement> sensor;  // its own measurement path; null: exact
    double y_meas = 0.0;                  // its last reading (NaN before the first)
    std::optional<std::size_t> reference_task;  // whose command is its reference
    SignalPtr setpoint;                         // else this signal; null: r
    // The output it feeds back (set_task_feedback), read through feedback_sensor (null:
    // exactly); none: y's measured output through y's sensor.
    std::optional<std::size_t> feedback_output;
    Measurement* feedback_sensor = nullptr;
    ExecutionSpread execution;               // none unless set: every job computes for the delay
    std::optional<std::size_t> sensor_task;  // whose held reading it reads (set_task_sensor)
  };
  struct SensorTask {
    PeriodicTask schedule;
    std::size_t plant_output;
    Measurement* sensor;
    std::int64_t next_tick = 0;
    SimTime due = 0;       // the time of next_tick
    double reading = 0.0;  // at its last tick (NaN before the first)
  };
  struct InputSignal {
    std::size_t plant_input;
    SignalPtr signal;
    SampleImpulseCursor sample_impulses;  // at a discrete plant's samples, else none
  };

  std::size_t size() const override { return initial_state_.size(); }
  void rhs(double t_s, std::span<const double> x, std::span<double> dxdt) override;
  // The exact path's g = B u + c for a linear plant, without evaluating its components.
  void forcing(double t_s, std::span<double> g) override;
  std::size_t crossing_count() const override {
    return plant_->crossing_count() + threshold_events_.size();
  }
  void crossings(double t_s, std::span<const double> x, std::span<double> g) override;
  // Moves the plant's components to the modes (t, x, inputs_) call for and tells the
  // observers; crossed as Plant::update_modes. True when a mode changed (x may then have
  // changed too).
  bool update_modes(double t_s, std::span<double> x, std::span<const int> crossed, RunStats& stats);
  const Eigen::MatrixXd* constant_jacobian() const override {
    return linear_ ? &linear_A_ : nullptr;
  }
  // At an event: collects the holds' values, then adds the signals at t, with their
  // Kronecker deltas when t is a discrete plant's sample.
  void update_inputs(double t_s, const std::optional<std::int64_t>& sample);
  // Between events: the collected holds plus the signals at t.
  void add_input_signals(double t_s);
  // A log point between two events, while the stepper advances (DenseOutput).
  double next_output_s() const override;
  void output(double t_s, std::span<const double> x) override;
  // Writes the task's commands to its holds at t_s; true when a held plant input changed.
  static bool write_holds(TaskState& ts, double t_s);
  // Hands the observers the row at t_s.
  void record(double t_s, double r, std::span<const double> outputs, std::span<const double> states,
              bool logged);
  // At a located crossing: records the threshold events that crossed in their direction
  // (crossed: the monitors' flags). Returns the first stop event among them, if any.
  const ThresholdEvent* note_crossings(double t_s, std::span<const int> crossed,
                                       RunStats& stats) const;
  // At an event time: the monitors' values g = y - level for the outputs evaluated now.
  void monitor_values(std::span<const double> outputs, std::span<double> g) const;
  // When the task's next job starts, its job that started now finishing at `done`: its
  // next release, or after an overrun the first release from `done` on (skip) or `done`
  // (delay). Counts the overrun, the releases skipped up to `end` and a late start by `end`.
  static SimTime next_job(TaskState& ts, SimTime done, SimTime end, TaskOverruns& counts);
  // linear_A_, linear_B_, linear_c_ and outputs_see_inputs_ from the plant's linear model.
  void take_linear_model();
  std::unique_ptr<PlantStepper> make_stepper(const SolverChoice& choice, double t_s,
                                             std::span<const double> x);

  Plant* plant_ = nullptr;                     // a continuous plant, or
  std::optional<DiscretePlantTask> discrete_;  // a discrete one
  std::vector<double> initial_state_;          // the continuous states (none if discrete)
  SimulationOptions options_;
  SignalPtr reference_;
  SampleImpulseCursor reference_impulses_;  // at a discrete plant's samples, else none
  std::size_t output_ = 0;
  std::size_t measured_output_ = 0;
  Measurement* sensor_ = nullptr;
  std::optional<std::size_t> y_meas_task_;  // the first task reading y's sensor: the trace's y_meas
  std::optional<std::size_t> command_input_;
  std::optional<std::size_t> command_output_;
  std::vector<InputSignal> input_signals_;
  std::vector<TaskState> tasks_;
  std::vector<SensorTask> sensor_tasks_;
  std::vector<Observer*> observers_;
  std::vector<ThresholdEvent> threshold_events_;
  std::vector<double> monitors_before_;       // scratch: the monitors just before an event time
  std::vector<double> monitors_after_;        // and with the holds written there
  std::vector<std::string> command_columns_;  // the names of the tasks' command columns
  std::vector<std::string> reading_columns_;  // and of their reading columns
  std::vector<std::string> signal_columns_;   // and of the signal columns
  std::vector<SignalPtr> column_signals_;     // their signals
  std::vector<std::string> sensor_columns_;   // the names of the sensor tasks' columns
  std::vector<std::size_t> output_columns_;   // the plant outputs logged as columns
  std::vector<double> columns_;      // scratch: a row's states, commands, readings, ... outputs
  std::vector<double> held_inputs_;  // the holds' part of the plant inputs, per event
  std::vector<double> held_slopes_;  // and its slope [units / s], with ramped holds
  double held_at_s_ = 0.0;           // the event time they were collected at
  bool ramped_holds_ = false;        // a task drives a plant input through a ramped hold
  std::vector<double> inputs_;       // plant input values, rebuilt at every evaluation
  PeriodicTask log_task_{1, 0};      // the log points, from the options' period
  std::int64_t next_log_ = 0;        // the next log point's index
  SimTime advance_end_ = 0;          // the event the integrator is advancing to
  double y_meas_ = 0.0;              // the trace's y_meas (NaN before the first reading)
  bool linear_ = false;              // the plant is its linear model (no linearization notes)
  Eigen::MatrixXd linear_A_;         // its A: df/dx, the same at every (t, x)
  Eigen::MatrixXd linear_B_;         // df/du
  Eigen::VectorXd linear_c_;         // f(x = 0, u = 0): f = A x + B u + c
  bool outputs_see_inputs_ = true;   // false when a linear plant has no feedthrough (D = 0)
  bool ran_ = false;
};

}  // namespace cosim
