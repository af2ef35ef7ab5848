#include "cosim/engine/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cosim/core/error.hpp"
#include "cosim/core/stop_request.hpp"
#include "cosim/core/text.hpp"
#include "cosim/engine/exact_stepper.hpp"

namespace cosim {

namespace {

struct EventBreakpoint {
  SimTime time;
  bool jumps;
};

// A Dirac delta of `area` on a plant input, as the state jump x += area B(:, input) it
// causes: exact for a plant linear in its inputs, which integrates them.
struct StateJump {
  SimTime time;
  std::vector<double> dx;
};

// Records at t_s the threshold events whose monitor crossed zero in their direction
// (crossed(i): +1 rose, -1 fell, 0 not, as CVODE's root flags); returns the first stop
// event among them, if any.
template <typename Crossed>
const ThresholdEvent* note_events(const std::vector<ThresholdEvent>& events, double t_s,
                                  RunStats& stats, const Crossed& crossed) {
  const ThresholdEvent* stop = nullptr;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const ThresholdEvent& e = events[i];
    if (crossed(i) != (e.upward ? 1 : -1)) continue;
    stats.events[i].times_s.push_back(t_s);
    if (e.stops && stop == nullptr) stop = &e;
  }
  return stop;
}

// A monitor that a held command's jump moved from one side of zero to the other (or onto
// zero), in CVODE's words: +1 rose through zero, -1 fell, 0 not.
int jump_direction(double before, double after) {
  if (before < 0.0 && after >= 0.0) return 1;
  if (before > 0.0 && after <= 0.0) return -1;
  return 0;
}

// Refuses an impulse where the jump would not be exact or the Dirac would reach an output.
std::vector<StateJump> state_jumps(const Plant& plant, std::size_t plant_input,
                                   const std::vector<Impulse>& impulses) {
  const std::string input = "an impulse on plant input '" + plant.input_names()[plant_input] + "'";
  const LinearBlock lin = plant.linear_model();
  const auto u = static_cast<Eigen::Index>(plant_input);
  for (Eigen::Index y = 0; y < lin.D.rows(); ++y) {
    if (lin.D(y, u) != 0.0) {
      throw InputError(input + ": output '" + plant.output_names()[static_cast<std::size_t>(y)] +
                       "' depends on that input directly (feedthrough), so it would carry the "
                       "Dirac delta itself");
    }
  }
  const std::vector<std::string> notes = plant.linearization_notes();
  if (!notes.empty()) {
    throw InputError(input + ": the plant is not linear in its inputs (" + notes.front() +
                     "), so the state jump B * area would not be exact");
  }
  std::vector<StateJump> jumps;
  for (const Impulse& i : impulses) {
    std::vector<double> dx(plant.state_count());
    for (std::size_t k = 0; k < dx.size(); ++k) {
      dx[k] = i.area * lin.B(static_cast<Eigen::Index>(k), u);
    }
    jumps.push_back({seconds_to_simtime(i.time_s), std::move(dx)});
  }
  return jumps;
}

}  // namespace

Simulator::Simulator(Plant& plant, std::vector<double> initial_state, SimulationOptions options)
    : plant_(&plant),
      initial_state_(std::move(initial_state)),
      options_(options),
      reference_(constant_signal(0.0)),
      held_inputs_(plant.input_count(), 0.0),
      held_slopes_(plant.input_count(), 0.0),
      inputs_(plant.input_count(), 0.0) {
  if (initial_state_.size() != plant.state_count()) {
    throw InputError("initial state has " + std::to_string(initial_state_.size()) +
                     " values, the plant has " + std::to_string(plant.state_count()) + " states");
  }
  if (options_.duration <= 0) throw InputError("duration must be > 0");
  if (options_.log_period <= 0) throw InputError("log_period must be > 0");
}

Simulator::Simulator(DiscretePlant& plant, double period_s, std::int64_t samples)
    : discrete_(std::in_place, plant, period_s, samples),
      reference_(constant_signal(0.0)),
      reference_impulses_(discrete_->impulses(*reference_)),
      held_inputs_(1, 0.0),
      held_slopes_(1, 0.0),
      inputs_(1, 0.0) {
  // The run ends at the last sample, and every sample is a log point.
  options_.duration = discrete_->last_tick();
  options_.log_period = discrete_->period();
}

void Simulator::set_reference(SignalPtr reference) {
  reference_ = std::move(reference);
  if (discrete_) reference_impulses_ = SampleImpulseCursor(discrete_->impulses(*reference_));
}

void Simulator::set_output(std::size_t plant_output, Measurement* sensor) {
  output_ = plant_output;
  measured_output_ = plant_output;
  sensor_ = sensor;
}

void Simulator::set_command_input(std::size_t plant_input) {
  command_input_ = plant_input;
  command_output_.reset();
}

void Simulator::set_command_output(std::size_t plant_output) {
  command_output_ = plant_output;
  command_input_.reset();
}

void Simulator::add_input_signal(std::size_t plant_input, SignalPtr signal) {
  SampleImpulseCursor sample_impulses;
  if (discrete_) sample_impulses = SampleImpulseCursor(discrete_->impulses(*signal));
  input_signals_.push_back({plant_input, std::move(signal), std::move(sample_impulses)});
}

std::size_t Simulator::add_control_task(ControlTask task) {
  if (task.computation_delay < 0 || task.computation_delay >= task.schedule.period()) {
    throw InputError("controller computation delay must be >= 0 and below its period");
  }
  // The hold of a late tick must still come before the next tick can.
  if (task.computation_delay + task.schedule.jitter().max_late >= task.schedule.period()) {
    throw InputError(
        "controller computation delay plus its largest jitter must be below its "
        "period");
  }
  if (discrete_ && task.schedule.jitter().active()) {
    throw InputError("a controller of a discrete plant ticks at its samples: no jitter");
  }
  if (task.samplers.size() != task.controller->measurement_count()) {
    throw InputError("controller expects " + std::to_string(task.controller->measurement_count()) +
                     " measurements, " + std::to_string(task.samplers.size()) + " are wired");
  }
  // The plant's output at a tick is read before the controllers run there.
  if (discrete_ && discrete_->has_direct_feedthrough()) {
    throw InputError(
        "a feedback loop around a discrete plant with direct feedthrough (b_0 or D not 0): "
        "y(k) would depend on u(k), which depends on y(k)");
  }
  const std::size_t commands = task.controller->command_count();
  if (commands == 0) throw InputError("a controller gives no command");
  if (commands > 1 && (!task.command_input || task.further_inputs.size() != commands - 1)) {
    throw InputError("a controller with " + std::to_string(commands) +
                     " commands drives a plant input with each");
  }
  if (commands == 1 && !task.further_inputs.empty()) {
    throw InputError("a controller with one command drives one plant input");
  }
  if (commands > 1 && !plant_) throw InputError("a discrete plant has one input");
  std::vector<std::size_t> inputs;
  if (task.command_input) inputs.push_back(*task.command_input);
  inputs.insert(inputs.end(), task.further_inputs.begin(), task.further_inputs.end());
  std::vector<std::size_t> sorted = inputs;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    throw InputError("a controller drives a plant input with two of its commands");
  }
  const std::size_t n = task.samplers.size();
  tasks_.push_back({std::move(task),
                    std::vector<Hold>(commands),
                    std::move(inputs),
                    0,
                    0,
                    std::vector<double>(n, 0.0),
                    std::vector<double>(commands, 0.0),
                    std::nullopt,
                    nullptr,
                    0.0,
                    std::nullopt,
                    nullptr,
                    std::nullopt,
                    nullptr,
                    {},
                    std::nullopt});
  return tasks_.size() - 1;
}

std::size_t Simulator::add_sensor_task(PeriodicTask schedule, std::size_t plant_output,
                                       Measurement& sensor) {
  if (plant_ == nullptr) throw InputError("a discrete plant's sensor is read at its samples");
  if (plant_output >= plant_->output_count()) {
    throw InputError("a sensor reads plant output " + std::to_string(plant_output) +
                     ", which the plant does not have");
  }
  sensor_tasks_.push_back({schedule, plant_output, &sensor, 0, 0, 0.0});
  return sensor_tasks_.size() - 1;
}

void Simulator::set_task_sensor(std::size_t task, std::size_t sensor) {
  if (task >= tasks_.size() || sensor >= sensor_tasks_.size()) {
    throw InputError("a task reads a sensor task, and both must have been added");
  }
  tasks_[task].sensor_task = sensor;
}

void Simulator::set_task_reference(std::size_t task, std::size_t source) {
  if (task >= tasks_.size() || source >= task) {
    throw InputError("a task's reference must be the command of a task added before it");
  }
  if (tasks_[source].holds.size() > 1) {
    throw InputError("a task's reference is the one command of another task, not one of several");
  }
  tasks_[task].reference_task = source;
}

void Simulator::set_task_setpoint(std::size_t task, SignalPtr setpoint) {
  if (task >= tasks_.size()) throw InputError("a set-point for a task that was not added");
  if (!plant_) throw InputError("a controller of a discrete plant follows the set-point r");
  tasks_[task].setpoint = std::move(setpoint);
}

void Simulator::set_task_hold(std::size_t task, HoldKind kind) {
  if (task >= tasks_.size()) throw InputError("a hold for a task that was not added");
  if (discrete_ && kind != HoldKind::zero_order) {
    throw InputError("a discrete plant takes its input at its samples: only a zero-order hold");
  }
  TaskState& ts = tasks_[task];
  if (ts.holds.size() > 1 && kind != HoldKind::zero_order) {
    throw InputError("a controller with several commands holds them by zero-order holds");
  }
  ts.holds.front() = Hold(kind, simtime_to_seconds(ts.task.schedule.period()));
  ramped_holds_ |= kind != HoldKind::zero_order && !ts.inputs.empty();
}

void Simulator::set_task_feedback(std::size_t task, std::size_t plant_output, Measurement* sensor) {
  if (task >= tasks_.size())
    throw InputError("feedback for task " + std::to_string(task) + " of " +
                     std::to_string(tasks_.size()));
  if (plant_ == nullptr || plant_output >= plant_->output_count()) {
    throw InputError("a task feeds back plant output " + std::to_string(plant_output) +
                     ", which the plant does not have");
  }
  tasks_[task].feedback_output = plant_output;
  tasks_[task].feedback_sensor = sensor;
}

void Simulator::set_task_execution(std::size_t task, ExecutionSpread execution) {
  if (task >= tasks_.size()) throw InputError("an execution time for a task that was not added");
  if (!plant_) {
    throw InputError(
        "a controller of a discrete plant computes within its sample: no execution time");
  }
  tasks_[task].execution = execution;
}

namespace {

void check_task_columns(const std::vector<std::string>& names, std::size_t tasks,
                        const char* what) {
  if (names.size() != tasks) {
    throw InputError(std::to_string(names.size()) + " " + what + " column names for " +
                     std::to_string(tasks) + " tasks");
  }
}

}  // namespace

void Simulator::add_command_columns(std::vector<std::string> names) {
  std::size_t commands = 0;
  for (const TaskState& ts : tasks_) commands += ts.holds.size();
  if (names.size() != commands) {
    throw InputError(std::to_string(names.size()) + " command column names for " +
                     std::to_string(commands) + " commands");
  }
  command_columns_ = std::move(names);
}

void Simulator::add_reading_columns(std::vector<std::string> names) {
  check_task_columns(names, tasks_.size(), "reading");
  reading_columns_ = std::move(names);
}

void Simulator::add_sensor_columns(std::vector<std::string> names) {
  if (names.size() != sensor_tasks_.size()) {
    throw InputError(std::to_string(names.size()) + " sensor column names for " +
                     std::to_string(sensor_tasks_.size()) + " sensor tasks");
  }
  sensor_columns_ = std::move(names);
}

void Simulator::add_signal_columns(std::vector<std::string> names, std::vector<SignalPtr> signals) {
  if (names.size() != signals.size()) {
    throw InputError(std::to_string(names.size()) + " signal column names for " +
                     std::to_string(signals.size()) + " signals");
  }
  signal_columns_ = std::move(names);
  column_signals_ = std::move(signals);
}

void Simulator::add_output_columns(std::vector<std::size_t> plant_outputs) {
  if (!plant_) throw InputError("a discrete plant's output is the trace's y: no output columns");
  for (const std::size_t output : plant_outputs) {
    if (output >= plant_->output_count()) {
      throw InputError("an output column for plant output " + std::to_string(output) + " of " +
                       std::to_string(plant_->output_count()));
    }
  }
  output_columns_ = std::move(plant_outputs);
}

void Simulator::add_observer(Observer& observer) { observers_.push_back(&observer); }

void Simulator::add_threshold_event(ThresholdEvent event) {
  if (!plant_) {
    throw InputError("event '" + event.name +
                     "': threshold events need a continuous plant (a discrete one is run sample "
                     "by sample, with no root finding)");
  }
  if (event.plant_output >= plant_->output_names().size()) {
    throw InputError("event '" + event.name + "': no plant output " +
                     std::to_string(event.plant_output));
  }
  threshold_events_.push_back(std::move(event));
}

void Simulator::update_inputs(double t_s, const std::optional<std::int64_t>& sample) {
  // Only the driven inputs are cleared, one by one: the rest stay 0 from construction.
  // After a memset, the sums' loads stalled at every event (its stores do not forward).
  for (const TaskState& ts : tasks_) {
    for (const std::size_t input : ts.inputs) {
      held_inputs_[input] = 0.0;
      held_slopes_[input] = 0.0;
    }
  }
  for (const TaskState& ts : tasks_) {
    for (std::size_t i = 0; i < ts.inputs.size(); ++i) {
      held_inputs_[ts.inputs[i]] += ts.holds[i].value_at(t_s);
      if (ramped_holds_) held_slopes_[ts.inputs[i]] += ts.holds[i].slope();
    }
  }
  held_at_s_ = t_s;
  add_input_signals(t_s);
  if (!sample) return;
  for (InputSignal& s : input_signals_)
    inputs_[s.plant_input] += s.sample_impulses.area_at(*sample);
}

void Simulator::add_input_signals(double t_s) {
  // Without ramped holds the slopes are 0, and this is the held values, bit for bit.
  const double since_s = t_s - held_at_s_;
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    inputs_[i] = held_inputs_[i] + held_slopes_[i] * since_s;
  }
  for (const InputSignal& s : input_signals_) inputs_[s.plant_input] += s.signal->value(t_s);
}

// The holds do not change between events, so the right-hand side only adds the signals.
void Simulator::rhs(double t_s, std::span<const double> x, std::span<double> dxdt) {
  add_input_signals(t_s);
  plant_->derivatives(t_s, x, inputs_, dxdt);
}

// The plant's own crossing functions, then the threshold events' monitors g = y - level.
void Simulator::crossings(double t_s, std::span<const double> x, std::span<double> g) {
  add_input_signals(t_s);
  const std::size_t own = plant_->crossing_count();
  plant_->crossings(t_s, x, inputs_, g.first(own));  // leaves the outputs evaluated
  monitor_values(plant_->outputs(), g.subspan(own));
}

void Simulator::monitor_values(std::span<const double> outputs, std::span<double> g) const {
  for (std::size_t i = 0; i < threshold_events_.size(); ++i) {
    g[i] = outputs[threshold_events_[i].plant_output] - threshold_events_[i].level;
  }
}

const ThresholdEvent* Simulator::note_crossings(double t_s, std::span<const int> crossed,
                                                RunStats& stats) const {
  return note_events(threshold_events_, t_s, stats, [&](std::size_t i) { return crossed[i]; });
}

bool Simulator::update_modes(double t_s, std::span<double> x, std::span<const int> crossed,
                             RunStats& stats) {
  const auto changes = plant_->update_modes(t_s, x, inputs_, crossed);
  for (const Plant::ModeChange& change : changes) {
    for (Observer* o : observers_) o->mode_change(t_s, change.component->name(), change.what);
  }
  stats.mode_changes += static_cast<long>(changes.size());
  return !changes.empty();
}

SolverChoice Simulator::stepper_choice() const {
  if (!plant_) throw Error("simulator: a discrete plant has no stepper to choose");
  using Solver = IntegratorOptions::Solver;
  const Solver requested = options_.integrator.solver;
  if (requested == Solver::cvode) return {false, "solver.method asks for CVODE"};
  std::string why_not;
  if (!threshold_events_.empty()) why_not = "scenario events need root finding";
  if (why_not.empty() && ramped_holds_)
    why_not = "a controller's hold ramps its input between ticks";
  if (const std::vector<std::string> notes = plant_->linearization_notes();
      why_not.empty() && !notes.empty()) {
    why_not = "plant not linear: " + notes.front();
  }
  for (const InputSignal& s : input_signals_) {
    if (why_not.empty() && !s.signal->is_piecewise_constant()) {
      why_not = "plant input '" + plant_->input_names()[s.plant_input] +
                "' has a signal that is not piecewise constant";
    }
  }
  if (why_not.empty()) return {true, "linear plant, piecewise-constant inputs"};
  if (requested == Solver::exact) {
    throw InputError("solver.method: exact does not apply: " + why_not);
  }
  return {false, why_not};
}

void Simulator::take_linear_model() {
  LinearBlock model = plant_->linear_model();
  linear_A_ = std::move(model.A);
  linear_B_ = std::move(model.B);
  // The components' constant term (a plug-in may have one) is f at x = 0 and u = 0.
  const std::vector<double> zero_state(initial_state_.size(), 0.0);
  const std::vector<double> zero_inputs(plant_->input_count(), 0.0);
  linear_c_.resize(static_cast<Eigen::Index>(zero_state.size()));
  plant_->derivatives(0.0, zero_state, zero_inputs, {linear_c_.data(), zero_state.size()});
  outputs_see_inputs_ = !model.D.isZero(0.0);
}

void Simulator::forcing(double t_s, std::span<double> g) {
  add_input_signals(t_s);
  // By rows, not through Eigen's maps: its expression objects, built on the stack at
  // every restart, cost more than the few products of a plant's inputs.
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    double sum = linear_c_[row];
    for (std::size_t j = 0; j < inputs_.size(); ++j) {
      sum += linear_B_(row, static_cast<Eigen::Index>(j)) * inputs_[j];
    }
    g[i] = sum;
  }
}

std::unique_ptr<PlantStepper> Simulator::make_stepper(const SolverChoice& choice, double t_s,
                                                      std::span<const double> x) {
  if (choice.exact) {
    ForcedLinearSystem& linear = *this;
    return std::make_unique<ExactLinearStepper>(linear, linear_A_, t_s, x);
  }
  OdeSystem& system = *this;
  return std::make_unique<CvodeIntegrator>(system, options_.integrator, t_s, x);
}

RunStats Simulator::run() {
  if (ran_) throw Error("simulator: run() may be called once");
  ran_ = true;
  RunStats stats;
  stats.overruns.assign(tasks_.size(), TaskOverruns{});
  if (plant_) {
    stats.solver = stepper_choice();
    // A linear plant's Jacobian is its A: CVODE takes it instead of difference quotients.
    linear_ = plant_->linearization_notes().empty();
    if (linear_) take_linear_model();
  }
  const SimTime end = options_.duration;
  const double end_s = simtime_to_seconds(end);

  // Where the stepper must stop: the signals' breakpoints and the state jumps of their
  // impulses (a discrete plant reads the impulses at its samples instead, and integrates
  // nothing).
  std::vector<EventBreakpoint> breakpoints;
  std::vector<StateJump> jumps;
  if (plant_) {
    std::vector<Breakpoint> raw;
    for (const InputSignal& s : input_signals_) s.signal->append_breakpoints(end_s, raw);
    for (const InputSignal& s : input_signals_) {
      std::vector<Impulse> impulses;
      s.signal->append_impulses(end_s, impulses);
      if (impulses.empty()) continue;
      for (StateJump& j : state_jumps(*plant_, s.plant_input, impulses))
        jumps.push_back(std::move(j));
    }
    std::stable_sort(jumps.begin(), jumps.end(),
                     [](const StateJump& a, const StateJump& b) { return a.time < b.time; });
    for (const Breakpoint& b : raw) breakpoints.push_back({seconds_to_simtime(b.time_s), b.jumps});
    std::sort(breakpoints.begin(), breakpoints.end(),
              [](const EventBreakpoint& a, const EventBreakpoint& b) { return a.time < b.time; });
  }
  std::size_t next_breakpoint = 0;
  std::size_t next_jump = 0;

  log_task_ = PeriodicTask(options_.log_period, 0);
  next_log_ = 0;
  // With continuous states, log points are not events: the stepper serves them.
  const bool integrates = plant_ != nullptr && !initial_state_.empty();
  if (!threshold_events_.empty() && !integrates) {
    throw InputError("threshold events need a plant with continuous states (root finding)");
  }
  for (const ThresholdEvent& e : threshold_events_) stats.events.push_back({e.name, {}});
  monitors_before_.assign(threshold_events_.size(), 0.0);
  monitors_after_.assign(threshold_events_.size(), 0.0);
  y_meas_task_.reset();
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    TaskState& ts = tasks_[i];
    ts.next_tick = ts.task.schedule.first_tick_at_or_after(0);
    ts.due = ts.task.schedule.tick(ts.next_tick);
    if (!y_meas_task_ && !ts.feedback_output) y_meas_task_ = i;
    Measurement* const source = ts.feedback_output ? ts.feedback_sensor : sensor_;
    ts.sensor = source != nullptr ? source->path_for_task(i) : nullptr;
    ts.y_meas = std::numeric_limits<double>::quiet_NaN();
  }
  for (SensorTask& st : sensor_tasks_) {
    st.next_tick = st.schedule.first_tick_at_or_after(0);
    st.due = st.schedule.tick(st.next_tick);
    st.reading = std::numeric_limits<double>::quiet_NaN();
  }

  std::vector<std::string> column_names =
      plant_ ? plant_->state_names() : discrete_->column_names();
  column_names.insert(column_names.end(), command_columns_.begin(), command_columns_.end());
  column_names.insert(column_names.end(), reading_columns_.begin(), reading_columns_.end());
  column_names.insert(column_names.end(), signal_columns_.begin(), signal_columns_.end());
  column_names.insert(column_names.end(), sensor_columns_.begin(), sensor_columns_.end());
  for (const std::size_t o : output_columns_) column_names.push_back(plant_->output_names()[o]);
  columns_.assign(column_names.size(), 0.0);
  for (Observer* o : observers_) o->begin(column_names);

  std::unique_ptr<PlantStepper> stepper;
  std::vector<double> x = initial_state_;
  y_meas_ = std::numeric_limits<double>::quiet_NaN();
  SimTime t = 0;
  while (true) {
    const double t_s = simtime_to_seconds(t);
    throw_if_stop_requested(t_s);
    bool jumped = false;

    // 1. Scenario events due at t.
    for (TaskState& ts : tasks_) {
      if (ts.pending_at == t) {
        jumped |= write_holds(ts, t_s);
        ts.pending_at.reset();
      }
    }
    while (next_breakpoint < breakpoints.size() && breakpoints[next_breakpoint].time <= t) {
      jumped |= breakpoints[next_breakpoint].jumps && breakpoints[next_breakpoint].time == t;
      ++next_breakpoint;
    }
    // Impulses: the state after the jump is the state at t (right-continuous), so the
    // sample and the log at t see it.
    bool state_jumped = false;
    while (next_jump < jumps.size() && jumps[next_jump].time <= t) {
      for (std::size_t k = 0; k < x.size(); ++k) x[k] += jumps[next_jump].dx[k];
      state_jumped = true;
      ++next_jump;
    }
    // A discrete plant's tick: its state moves to sample k, which the sample and log see.
    const std::optional<std::int64_t> sample = discrete_ ? discrete_->tick(t) : std::nullopt;

    // 2. Sample the plant with the holds as they were just before t.
    update_inputs(t_s, sample);
    if (plant_) {
      // An input that jumped at t may have passed a component's threshold.
      state_jumped |= update_modes(t_s, x, {}, stats);
      plant_->evaluate(t_s, x, inputs_);
      monitor_values(plant_->outputs(), monitors_before_);
    } else if (sample) {
      discrete_->evaluate(inputs_[0]);  // between its ticks y(k) is held
    }
    const std::span<const double> outputs = plant_ ? plant_->outputs() : discrete_->outputs();
    const std::span<const double> states = plant_ ? std::span<const double>(x) : discrete_->state();
    const bool log_due = log_task_.tick(next_log_) == t;
    bool any_task_due = false;
    for (const TaskState& ts : tasks_) any_task_due |= ts.due == t;
    const double y_true = outputs[measured_output_];
    if (tasks_.empty() && log_due) {
      y_meas_ = sensor_ != nullptr ? sensor_->measure(t_s, y_true) : y_true;
    }
    // The sensors that tick now read before the controllers that tick now.
    for (SensorTask& st : sensor_tasks_) {
      if (st.due != t) continue;
      st.reading = st.sensor->measure(t_s, outputs[st.plant_output]);
      st.due = st.schedule.tick(++st.next_tick);
    }

    // 3-4. Run the controllers that are due and write the holds.
    double r = reference_->value(t_s);
    if (sample) r += reference_impulses_.area_at(*sample);
    bool held_changed = false;
    for (std::size_t task = 0; task < tasks_.size(); ++task) {
      TaskState& ts = tasks_[task];
      if (ts.due != t) continue;
      if (ts.sensor_task) {
        ts.y_meas = sensor_tasks_[*ts.sensor_task].reading;
      } else {
        // Read once per tick whether or not a sampler uses it, so the path's stream
        // depends on the task's ticks alone.
        const double sensed = ts.feedback_output ? outputs[*ts.feedback_output] : y_true;
        ts.y_meas = ts.sensor != nullptr ? ts.sensor->measure(t_s, sensed) : sensed;
      }
      for (std::size_t i = 0; i < ts.task.samplers.size(); ++i) {
        ts.measurements[i] = ts.task.samplers[i].sample(states, outputs, ts.y_meas);
      }
      const double reference = ts.reference_task
                                   ? tasks_[*ts.reference_task].holds.front().value_at(t_s)
                               : ts.setpoint ? ts.setpoint->value(t_s)
                                             : r;
      if (ts.commands.size() == 1) {
        ts.commands.front() = ts.task.controller->update(reference, ts.measurements);
      } else {
        ts.task.controller->update_commands(reference, ts.measurements, ts.commands);
      }
      for (const double command : ts.commands) {
        if (!std::isfinite(command)) {
          throw SimulationError(
              "controller produced a non-finite command at t = " + time_text(t_s) + " s", t_s);
        }
      }
      const SimTime computing = ts.task.computation_delay + ts.execution.of_job(ts.next_tick);
      if (computing == 0) {
        held_changed |= write_holds(ts, t_s);
      } else {
        ts.pending_at = t + computing;
      }
      ts.due = next_job(ts, t + computing, end, stats.overruns[task]);
      ++stats.overruns[task].jobs;
      ++stats.controller_ticks;
    }
    jumped |= held_changed;
    if (y_meas_task_) y_meas_ = tasks_[*y_meas_task_].y_meas;

    // 5. Notify the observers, with the holds as they are from t on (the end time is
    // always a log point, so the trace ends where the run does). A discrete plant takes
    // its input u(k) from them; its y(k) stands, for under a controller it has no
    // feedthrough.
    const ThresholdEvent* stop = nullptr;
    if (held_changed) {
      update_inputs(t_s, sample);
      // Without feedthrough, the outputs evaluated before the writes stand.
      if (plant_ && (outputs_see_inputs_ || !threshold_events_.empty())) {
        state_jumped |= update_modes(t_s, x, {}, stats);
        plant_->evaluate(t_s, x, inputs_);
        // A held command that jumps an output (feedthrough) may cross a level at t,
        // where CVODE, restarted after the jump, cannot see it.
        monitor_values(plant_->outputs(), monitors_after_);
        stop = note_events(threshold_events_, t_s, stats, [&](std::size_t i) {
          return jump_direction(monitors_before_[i], monitors_after_[i]);
        });
      }
    }
    if (sample) discrete_->take_input(inputs_[0]);
    if (log_due || any_task_due || t == end || stop) {
      const bool logged = log_due || t == end || stop || (options_.log_ticks && any_task_due);
      record(t_s, r, outputs, plant_ ? states : discrete_->columns(), logged);
    }
    if (log_due) ++next_log_;
    if (stop) {
      stats.stopped_by = EventStop{stop->name, t_s};
      break;
    }
    if (t >= end) break;

    // 6. Move the plant to the next event: integrate, when it has continuous states.
    SimTime next = integrates ? end : std::min(end, log_task_.tick(next_log_));
    for (const TaskState& ts : tasks_) {
      next = std::min(next, ts.due);
      if (ts.pending_at) next = std::min(next, *ts.pending_at);
    }
    for (const SensorTask& st : sensor_tasks_) next = std::min(next, st.due);
    if (next_breakpoint < breakpoints.size()) {
      next = std::min(next, breakpoints[next_breakpoint].time);
    }
    if (next_jump < jumps.size()) next = std::min(next, jumps[next_jump].time);
    if (discrete_) next = std::min(next, discrete_->next_tick());
    if (!x.empty()) {
      if (!stepper) {
        stepper = make_stepper(*stats.solver, t_s, x);
      } else if (state_jumped) {
        stepper->reinitialize(x);
      } else if (jumped) {
        stepper->reinitialize();
      }
      advance_end_ = next;
      // An event inside the plant stops the advance where it happens: the modes change
      // and the stepper restarts there, as it would at a held input's jump.
      const double next_s = simtime_to_seconds(next);
      const std::size_t own = plant_->crossing_count();
      while (stepper->advance_to(next_s, this) == PlantStepper::Advance::crossing) {
        const double t_crossing_s = stepper->time();
        const auto state = stepper->state();
        std::copy(state.begin(), state.end(), x.begin());
        add_input_signals(t_crossing_s);
        const std::span<const int> crossed = stepper->crossed();
        update_modes(t_crossing_s, x, crossed.first(own), stats);
        if (const ThresholdEvent* crossed_stop =
                note_crossings(t_crossing_s, crossed.subspan(own), stats)) {
          // The run ends here: the crossing is the trace's last row.
          output(t_crossing_s, x);
          stats.stopped_by = EventStop{crossed_stop->name, t_crossing_s};
          stats.integrator = stepper->stats();
          return stats;
        }
        stepper->reinitialize(x);
        if (t_crossing_s >= next_s) break;
      }
      const auto state = stepper->state();
      std::copy(state.begin(), state.end(), x.begin());
      if (!std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) {
        throw SimulationError("the plant state became non-finite at t = " +
                                  time_text(simtime_to_seconds(next)) + " s",
                              simtime_to_seconds(next));
      }
    }
    t = next;
  }
  if (stepper) stats.integrator = stepper->stats();
  return stats;
}

bool Simulator::write_holds(TaskState& ts, double t_s) {
  bool changed = false;
  for (std::size_t i = 0; i < ts.holds.size(); ++i)
    changed |= ts.holds[i].write(t_s, ts.commands[i]);
  // A command that only sets a reference changes no plant input.
  return changed && !ts.inputs.empty();
}

SimTime Simulator::next_job(TaskState& ts, SimTime done, SimTime end, TaskOverruns& counts) {
  const PeriodicTask& schedule = ts.task.schedule;
  SimTime release = schedule.tick(++ts.next_tick);
  if (release >= done) return release;
  ++counts.overruns;
  if (ts.execution.overrun == OverrunPolicy::delay) {
    counts.late_starts += done <= end;
    return done;
  }
  while (release < done) {
    counts.skipped += release <= end;
    release = schedule.tick(++ts.next_tick);
  }
  return release;
}

double Simulator::next_output_s() const {
  const SimTime next = log_task_.tick(next_log_);
  return next < advance_end_ ? simtime_to_seconds(next) : std::numeric_limits<double>::infinity();
}

// Nothing here feeds back: the holds stand between events, and the sensor is read for the
// trace only in open loop, where no controller samples it.
void Simulator::output(double t_s, std::span<const double> x) {
  throw_if_stop_requested(t_s);  // a long advance between events has a log point per period
  add_input_signals(t_s);
  plant_->evaluate(t_s, x, inputs_);
  const std::span<const double> outputs = plant_->outputs();
  if (tasks_.empty()) {
    const double y_true = outputs[measured_output_];
    y_meas_ = sensor_ != nullptr ? sensor_->measure(t_s, y_true) : y_true;
  }
  record(t_s, reference_->value(t_s), outputs, x, true);
  ++next_log_;
}

void Simulator::record(double t_s, double r, std::span<const double> outputs,
                       std::span<const double> states, bool logged) {
  const double u = command_input_    ? inputs_[*command_input_]
                   : command_output_ ? outputs[*command_output_]
                                     : 0.0;
  std::span<const double> columns = states;
  if (columns_.size() > states.size()) {
    // Copied into the scratch row allocated before the run.
    auto column = std::copy(states.begin(), states.end(), columns_.begin());
    if (!command_columns_.empty()) {
      for (const TaskState& ts : tasks_) {
        for (const Hold& hold : ts.holds) *column++ = hold.value_at(t_s);
      }
    }
    if (!reading_columns_.empty()) {
      for (const TaskState& ts : tasks_) *column++ = ts.y_meas;
    }
    for (const SignalPtr& signal : column_signals_) *column++ = signal->value(t_s);
    if (!sensor_columns_.empty()) {
      for (const SensorTask& st : sensor_tasks_) *column++ = st.reading;
    }
    for (const std::size_t o : output_columns_) *column++ = outputs[o];
    columns = columns_;
  }
  const TraceRow row{t_s, r, outputs[output_], y_meas_, u, columns, outputs, logged};
  for (Observer* o : observers_) o->record(row);
}

}  // namespace cosim
