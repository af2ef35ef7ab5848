#include "cosim/assembly/scenario.hpp"

#include <algorithm>
#include <map>

#include "assembly/controller_section.hpp"
#include "assembly/scenario_time.hpp"
#include "assembly/sensor_section.hpp"
#include "assembly/signal_name.hpp"
#include "assembly/task_timing_spec.hpp"
#include "assembly/yaml_document.hpp"
#include "cosim/assembly/scenario_overrides.hpp"
#include "cosim/assembly/signal_parser.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/engine/sim_time.hpp"

namespace cosim {

namespace {

// "a.b -> c.d" in plant.connections.
Located<Connection> parse_connection(const ParameterNode& node, const std::string& file) {
  const std::string text = node.is_scalar() ? node.text() : "";
  const std::size_t arrow = text.find("->");
  const auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
    return s;
  };
  if (arrow == std::string::npos || trim(text.substr(0, arrow)).empty() ||
      trim(text.substr(arrow + 2)).empty()) {
    throw InputError(parameter_location(file, node) +
                     ": plant.connections: expected 'component.output -> component.input'");
  }
  return {{trim(text.substr(0, arrow)), trim(text.substr(arrow + 2))},
          parameter_location(file, node)};
}

// A component input takes one driver, a connection or a plant input: two would be added,
// which no file means (a second `- a.y -> b.u`, a plant input on a wired input).
void require_single_drivers(const PlantSpec& plant) {
  std::map<std::string, std::string> driver;  // component input -> what drives it, and where
  const auto drive = [&](const std::string& input, const std::string& location,
                         const std::string& key, const std::string& by) {
    const auto [first, fresh] = driver.emplace(input, by + " at " + location);
    if (!fresh) {
      throw InputError(location + ": " + key + ": '" + input + "' is driven already, by " +
                       first->second + " (a component input takes one driver)");
    }
  };
  for (const auto& c : plant.connections) {
    drive(c.value.to, c.location, "plant.connections",
          "the connection '" + c.value.from + " -> " + c.value.to + "'");
  }
  for (const PlantInput& in : plant.inputs) {
    drive(in.to, in.location, "plant.inputs." + in.name, "plant input '" + in.name + "'");
  }
}

PlantSpec parse_plant(ParameterMap m) {
  PlantSpec plant;
  ParameterMap components = m.map("components");
  for (const std::string& name : components.keys()) {
    ParameterMap c = components.map(name);
    std::string type = c.string("type");
    plant.components.push_back({name, std::move(type), std::move(c)});
  }
  if (plant.components.empty()) m.fail("components", "the plant needs at least one component");
  if (m.has("connections")) {
    for (const ParameterNode& item : m.sequence("connections")) {
      plant.connections.push_back(parse_connection(item, m.file()));
    }
  }
  m.allow("connections");  // a plant of one component needs none
  ParameterMap inputs = m.map("inputs");
  for (const std::string& name : inputs.keys()) {
    plant.inputs.push_back({name, inputs.string(name), inputs.location(inputs.node(name))});
  }
  require_single_drivers(plant);
  plant.output = {m.string("output"), m.location(m.node("output"))};
  if (m.has("initial_state")) {
    ParameterMap initial = m.map("initial_state");
    for (const std::string& name : initial.keys()) {
      plant.initial_state.push_back(
          {{name, initial.number(name)}, initial.location(initial.node(name))});
    }
  }
  m.allow("initial_state");
  m.reject_unknown_keys();
  return plant;
}

IntegratorOptions parse_solver(ParameterMap m) {
  IntegratorOptions o;
  // auto: the exact path where it applies, else CVODE with BDF; cvode and bdf: CVODE with
  // BDF always; adams: CVODE with Adams-Moulton; exact: the exact path or an error.
  using Solver = IntegratorOptions::Solver;
  const std::string method = m.optional_string("method").value_or("auto");
  if (method == "auto") {
    o.solver = Solver::automatic;
  } else if (method == "exact") {
    o.solver = Solver::exact;
  } else if (method == "cvode" || method == "bdf") {
    o.solver = Solver::cvode;
  } else if (method == "adams") {
    o.solver = Solver::cvode;
    o.method = IntegratorOptions::Method::adams;
  } else {
    m.fail("method", "unknown method '" + method + "' (known: auto, exact, cvode, bdf, adams)");
  }
  // CVODE needs rtol above its unit roundoff (2.2e-16) to make progress, and a looser one
  // than 10% is no accuracy at all. Below 1e-100 atol gives error weights 1 / atol whose
  // squares overflow in CVODE's norms; 1e6 is above any state error a run could accept.
  if (m.has("rtol")) o.rtol = m.number_in("rtol", 1e-14, 0.1);
  if (m.has("atol")) o.atol = m.number_in("atol", 1e-100, 1e6);
  if (m.has("max_step")) o.max_step_s = m.positive_number("max_step");
  m.allow("rtol");
  m.allow("atol");
  m.allow("max_step");
  m.reject_unknown_keys();
  return o;
}

// setpoints: {NAME: signal, ...}: set-points by name, which a controller's `reference`
// names (the controller section checks that and warns about one that none names).
void parse_setpoints(ParameterMap& root, Scenario& s, SignalReading& signals) {
  ParameterMap m = root.map("setpoints");
  for (const std::string& name : m.keys()) {
    if (!is_word(name))
      m.fail(name, "'" + name + "': a set-point's name is letters, digits and '_'");
    if (name == "setpoint") m.fail(name, "'setpoint' names the scenario's set-point");
    s.setpoints.emplace_back(name, parse_signal(m.node(name), m.key_path(name), signals));
  }
  if (s.setpoints.empty()) root.fail("setpoints", "expected a mapping of named set-points");
}

void parse_disturbances(ParameterMap m, Scenario& s, SignalReading& signals) {
  if (m.has("inputs")) {
    ParameterMap inputs = m.map("inputs");
    for (const std::string& name : inputs.keys()) {
      if (!s.plant.has_input(name)) {
        inputs.fail(name, "'" + name + "' is not one of plant.inputs");
      }
      s.input_disturbances.emplace_back(
          name, parse_signal(inputs.node(name), inputs.key_path(name), signals));
    }
  }
  m.allow("inputs");
  if (m.has("sensor_noise")) {
    s.sensor_noise = parse_sensor_noise(m.map("sensor_noise"), signals);
  }
  m.allow("sensor_noise");
  m.reject_unknown_keys();
}

bool is_one_of(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// band for time_in_band, after for the peak deviations; each only with its metrics.
void parse_metric_parameters(ParameterMap& m, SpecCheck& spec, double duration_s) {
  const bool wants_band = spec.metric == "time_in_band";
  const bool wants_after = spec.metric == "disturbance_peak" || spec.metric == "noise_peak";
  if (wants_band != m.has("band")) {
    m.fail(wants_band ? "metric" : "band",
           wants_band ? "time_in_band needs band (the half-width around the final set-point)"
                      : "band goes with metric time_in_band only");
  }
  if (wants_after != m.has("after")) {
    m.fail(wants_after ? "metric" : "after",
           wants_after ? spec.metric + " needs after [s] (the start of its window)"
                       : "after goes with metrics disturbance_peak and noise_peak only");
  }
  const bool wants_range = spec.metric == "loop_gain_min" || spec.metric == "loop_gain_max";
  if (wants_range != (m.has("above_rad_s") || m.has("below_rad_s"))) {
    m.fail(wants_range ? "metric" : (m.has("above_rad_s") ? "above_rad_s" : "below_rad_s"),
           wants_range
               ? spec.metric + " needs above_rad_s and/or below_rad_s (its frequency range)"
               : "above_rad_s and below_rad_s go with loop_gain_min and loop_gain_max only");
  }
  if (m.has("above_rad_s")) spec.above_rad_s = m.positive_number("above_rad_s");
  if (m.has("below_rad_s")) spec.below_rad_s = m.positive_number("below_rad_s");
  m.allow("above_rad_s");
  m.allow("below_rad_s");
  if (spec.above_rad_s && spec.below_rad_s && *spec.above_rad_s >= *spec.below_rad_s) {
    m.fail("below_rad_s", "must be above above_rad_s");
  }
  if (wants_band) spec.band = m.positive_number("band");
  if (wants_after) {
    spec.after_s = m.non_negative_number("after");
    if (*spec.after_s >= duration_s) m.fail("after", "must be below the duration");
  }
  if (is_one_of(frequency_metric_names(), spec.metric)) {
    for (const char* key : {"from", "to"}) {
      if (m.has(key))
        m.fail(key, std::string(key) + " (a time window) goes with the trace's metrics, not with " +
                        spec.metric);
    }
    return;
  }
  if (m.has("from")) {
    spec.from_s = m.non_negative_number("from");
    if (*spec.from_s >= duration_s) m.fail("from", "must be below the duration");
  }
  if (m.has("to")) {
    spec.to_s = m.positive_number("to");
    if (*spec.to_s > duration_s) m.fail("to", "must not exceed the duration");
    if (spec.from_s && *spec.to_s <= *spec.from_s) m.fail("to", "must be above from");
  }
}

// events: each a threshold on a plant output; whether the output exists is checked
// against the assembled plant (ScenarioRun), at the signal key's line.
std::vector<EventSpec> parse_events(ParameterMap& root) {
  std::vector<EventSpec> events;
  const auto items = root.sequence("events");
  for (std::size_t i = 0; i < items.size(); ++i) {
    ParameterMap m(items[i], root.file(), "events." + std::to_string(i));
    EventSpec e;
    e.name = m.string("name");
    if (e.name.empty()) m.fail("name", "must be a non-empty name");
    for (const EventSpec& before : events) {
      if (before.name == e.name) m.fail("name", "'" + e.name + "' names an event already");
    }
    e.signal = m.string("signal");
    e.signal_location = m.location(m.node("signal")) + ": " + m.key_path("signal");
    const auto above = m.optional_number("above");
    const auto below = m.optional_number("below");
    if (above && below) m.fail("below", "give one of above and below, not both");
    if (!above && !below) m.fail_here("an event needs one of above and below");
    e.upward = above.has_value();
    e.level = above ? *above : *below;
    const std::string action = m.string("action");
    if (action != "stop" && action != "record") {
      m.fail("action", "unknown action '" + action + "' (known: stop, record)");
    }
    e.stops = action == "stop";
    m.reject_unknown_keys();
    events.push_back(std::move(e));
  }
  return events;
}

// loop: the name of a controller of the controllers: list whose loop the spec is on.
std::string parse_spec_loop(ParameterMap& m, const Scenario& s) {
  const std::string loop = m.string("loop");
  if (s.outer_controllers.empty()) {
    m.fail("loop", "names a controller of a controllers: list; this scenario has one loop");
  }
  std::vector<std::string> names;
  for (const ControllerSpec& c : s.outer_controllers) names.push_back(c.name);
  names.push_back(s.controller->name);
  if (!is_one_of(names, loop)) {
    m.fail("loop", "'" + loop + "' is not a controller (controllers: " + joined(names) + ")");
  }
  return loop;
}

// command: the plant input of the spec's controller (its loop's, or the single one) at
// which a frequency-domain spec reads that controller's loop, broken there alone.
std::string parse_spec_command(ParameterMap& m, const Scenario& s, const SpecCheck& spec) {
  const std::string command = m.string("command");
  if (!is_one_of(frequency_metric_names(), spec.metric) || spec.metric == "return_difference_min") {
    m.fail("command", spec.metric == "return_difference_min"
                          ? "return_difference_min breaks every command at once: give none"
                          : "names the command at which a frequency-domain spec breaks its "
                            "loop; " +
                                spec.metric + " is read from the trace");
  }
  const ControllerSpec* c = s.controller ? &*s.controller : nullptr;
  for (const ControllerSpec& outer : s.outer_controllers) {
    if (outer.name == spec.loop) c = &outer;
  }
  if (c == nullptr) m.fail("command", "the scenario has no controller");
  const std::string called = spec.loop.empty() ? "the controller" : "'" + spec.loop + "'";
  if (c->further_commands.empty()) {
    m.fail("command", called + " gives one command: its loop gain is broken there already");
  }
  if (!is_one_of(c->commands(), command)) {
    m.fail("command", "'" + command + "' is not a command of " + called +
                          " (commands: " + joined(c->commands()) + ")");
  }
  return command;
}

std::vector<SpecCheck> parse_specs(ParameterMap& root, const Scenario& s) {
  const double duration_s = s.duration_s;
  std::vector<SpecCheck> specs;
  const auto items = root.sequence("specs");
  for (std::size_t i = 0; i < items.size(); ++i) {
    ParameterMap m(items[i], root.file(), "specs." + std::to_string(i));
    SpecCheck spec{};
    spec.metric = m.string("metric");
    if (!is_one_of(spec_metric_names(), spec.metric) &&
        !is_one_of(parameterized_metric_names(), spec.metric) &&
        !is_one_of(frequency_metric_names(), spec.metric)) {
      std::string list;
      for (const auto* names :
           {&spec_metric_names(), &parameterized_metric_names(), &frequency_metric_names()}) {
        for (const auto& n : *names) list += (list.empty() ? "" : ", ") + n;
      }
      m.fail("metric", "unknown metric '" + spec.metric + "' (known: " + list + ")");
    }
    // A cascade has no one loop gain: one per loop, named by loop.
    if (is_one_of(frequency_metric_names(), spec.metric) && !s.outer_controllers.empty() &&
        !m.has("loop")) {
      m.fail("metric", spec.metric +
                           " reads a loop gain, and a cascade has one per loop: name "
                           "the controller whose loop it is with loop");
    }
    parse_metric_parameters(m, spec, duration_s);
    if (m.has("loop")) spec.loop = parse_spec_loop(m, s);
    if (m.has("command")) spec.command = parse_spec_command(m, s, spec);
    const auto max = m.optional_number("max");
    const auto min = m.optional_number("min");
    if (max.has_value() == min.has_value()) m.fail_here("a spec needs exactly one of max and min");
    spec.is_upper_bound = max.has_value();
    spec.bound = max ? *max : *min;
    // The name says which bound: the least |L| over the range is at least min, and so on.
    const bool names_bound = is_one_of(frequency_metric_names(), spec.metric);
    if (names_bound && spec.is_upper_bound != (spec.metric == "loop_gain_max")) {
      m.fail(spec.is_upper_bound ? "max" : "min",
             spec.metric + " takes " + (spec.metric == "loop_gain_max" ? "max" : "min"));
    }
    m.reject_unknown_keys();
    specs.push_back(spec);
  }
  return specs;
}

bool parse_flag(ParameterMap& m, std::string_view key, bool fallback) {
  const std::optional<std::string> value = m.optional_string(key);
  if (!value) return fallback;
  if (*value == "true") return true;
  if (*value == "false") return false;
  m.fail(key, "must be true or false, not '" + *value + "'");
}

// log: {period, ticks, trace, outputs}; the top-level log_period: P is the short form of
// log: {period: P}. A discrete plant logs every sample: only trace applies to it. The
// trace's rows are within the log_rows limit: the log points, duration / period + 1, and
// with ticks: true the controller's ticks as well (s.controller is parsed).
void parse_log(ParameterMap& root, Scenario& s) {
  root.allow("log_period");
  root.allow("log");
  std::optional<ParameterMap> log;
  if (root.has("log")) log.emplace(root.map("log"));
  if (log && s.discrete_plant) {
    for (const char* key : {"period", "ticks", "outputs"}) {
      if (log->has(key))
        log->fail(key, "does not apply to a discrete plant (run sample by sample)");
    }
  }
  const bool short_form = root.has("log_period");
  if (short_form && log && log->has("period")) {
    root.fail("log_period", "give log_period or log.period, not both");
  }
  s.log_period_s = s.duration_s / 1000.0;
  if (short_form || (log && log->has("period"))) {
    ParameterMap& m = short_form ? root : *log;
    const char* key = short_form ? "log_period" : "period";
    s.log_period_s = time_span(m, key);
    m.require_within(key, Limit::log_rows, ticks_over(s.duration_s, s.log_period_s),
                     "log rows (duration " + time_text(s.duration_s) + " s / " +
                         (short_form ? "log_period " : "log.period ") + time_text(s.log_period_s) +
                         " s + 1)");
  } else if (!s.discrete_plant && seconds_to_simtime(s.log_period_s) <= 0) {
    root.fail("duration", time_text(s.duration_s) +
                              " s makes the default log period (duration / 1000) shorter than 1 "
                              "ns: give log_period");
  }
  if (!log) return;
  s.log_ticks = parse_flag(*log, "ticks", false);
  s.write_trace = parse_flag(*log, "trace", true);
  if (log->has("outputs")) {
    const std::vector<std::string> names = log->strings("outputs");
    for (std::size_t i = 0; i < names.size(); ++i) {
      s.log_outputs.push_back(
          {names[i], log->location(log->node("outputs")[i]) + ": " + log->key_path("outputs")});
    }
  }
  if (s.log_ticks && s.controller) {
    log->require_within(
        "ticks", Limit::log_rows, ticks_over(s.duration_s, s.log_period_s) + controller_ticks(s),
        "log rows (the log points, duration " + time_text(s.duration_s) + " s / log period " +
            time_text(s.log_period_s) + " s + 1, and the controllers' ticks)");
  }
  log->reject_unknown_keys();
}

// Each key is a --set path; its values are scalars, checked when each variant loads. Every
// combination is a variant, which validate builds and compare runs.
std::vector<CompareAxis> parse_compare(ParameterMap m) {
  std::vector<CompareAxis> axes;
  double variants = 1.0;
  for (const std::string& key : m.keys()) {
    const ParameterNode& values = m.node(key);
    if (!values.is_list() || values.size() == 0) m.fail(key, "expected a non-empty list of values");
    CompareAxis axis{key, {}, {}};
    for (const auto& v : values) {
      if (!v.is_scalar()) m.fail(key, "expected a list of values");
      axis.values.push_back(v.text());
      axis.locations.push_back(m.location(v));
    }
    variants *= static_cast<double>(axis.values.size());
    m.require_within(key, Limit::compare_variants, variants,
                     "variants (every combination of the values so far)");
    axes.push_back(std::move(axis));
  }
  return axes;
}

}  // namespace

bool PlantSpec::has_input(const std::string& name) const {
  return std::any_of(inputs.begin(), inputs.end(),
                     [&](const PlantInput& in) { return in.name == name; });
}

const std::vector<std::string>& spec_metric_names() {
  static const std::vector<std::string> names{
      "rise_time", "settling_time_5", "settling_time_2",    "overshoot_pct",
      "peak",      "peak_time",       "steady_state_error", "iae",
      "max_abs_u", "phase_lag_deg",   "amplitude_ratio"};
  return names;
}

const std::vector<std::string>& parameterized_metric_names() {
  static const std::vector<std::string> names{"time_in_band", "disturbance_peak", "noise_peak"};
  return names;
}

const std::vector<std::string>& frequency_metric_names() {
  static const std::vector<std::string> names{"loop_gain_min", "loop_gain_max", "phase_margin_min",
                                              "return_difference_min"};
  return names;
}

Scenario load_scenario(const std::filesystem::path& path, const std::vector<std::string>& overrides,
                       const ResourceLimits& limits) {
  const std::string file = path.string();
  ParameterNode root = load_yaml_file(file, limits);
  for (const std::string& o : overrides) apply_override(root, o, file);

  ParameterMap m(std::move(root), file, "", limits);
  Scenario s;
  s.file = file;
  s.limits = limits;
  s.name = m.string("name");
  if (s.name.empty() || s.name.find_first_of("/\\") != std::string::npos || s.name == "." ||
      s.name == "..") {
    m.fail("name", "must be a non-empty name without '/' (it names the results folder)");
  }
  s.description = m.optional_string("description").value_or("");
  s.duration_s = time_span(m, "duration");
  if (m.has("solver")) {
    ParameterMap solver = m.map("solver");
    if (solver.has("method")) s.solver_method_location = solver.location(solver.node("method"));
    s.solver = parse_solver(solver);
  }
  m.allow("solver");
  ParameterMap plant = m.map("plant");
  if (plant.has("discrete")) {
    s.discrete_plant = parse_discrete_plant(plant);
    for (const char* key : {"log_period", "solver", "sensor", "sensors", "disturbances"}) {
      if (m.has(key)) m.fail(key, "does not apply to a discrete plant (run sample by sample)");
    }
    const double period_s = s.discrete_plant->sample_period_s();
    m.require_within("duration", Limit::log_rows, ticks_over(s.duration_s, period_s),
                     "samples of the discrete plant, each a trace row (duration " +
                         time_text(s.duration_s) + " / period " + time_text(period_s) + " + 1)");
  } else {
    s.plant = parse_plant(plant);
  }
  if (m.has("sensor")) {
    ParameterMap sensor = m.map("sensor");
    if (sensor.has("quantization"))
      s.quantization_step = sensor.non_negative_number("quantization");
    sensor.allow("quantization");
    if (sensor.has("anti_aliasing"))
      s.anti_aliasing_cutoff_hz = parse_anti_aliasing(sensor.map("anti_aliasing"));
    sensor.allow("anti_aliasing");
    sensor.reject_unknown_keys();
  }
  m.allow("sensor");
  SignalReading signals{
      file, limits, s.duration_s,
      s.discrete_plant ? std::optional(s.discrete_plant->sample_period_s()) : std::nullopt};
  if (m.has("setpoints")) parse_setpoints(m, s, signals);
  m.allow("setpoints");
  if (m.has("controller") && m.has("controllers")) {
    m.fail("controllers", "give controller (one) or controllers (a list), not both");
  }
  if (m.has("controller")) {
    s.controller = s.discrete_plant
                       ? parse_discrete_controller(m.map("controller"), *s.discrete_plant)
                       : parse_controller(m.map("controller"), s);
  }
  m.allow("controller");
  if (m.has("controllers")) {
    if (s.discrete_plant)
      m.fail("controllers", "a discrete plant runs one controller (controller:)");
    parse_controller_list(m, s);
  }
  m.allow("controllers");
  parse_log(m, s);
  if (!s.setpoints.empty() && s.outer_controllers.empty()) {
    m.fail("setpoints",
           "named set-points are the references of several controllers (a controllers: list of "
           "two or more); one controller reads `setpoint`");
  }
  s.setpoint = parse_signal(m.node("setpoint"), "setpoint", signals);
  if (m.has("disturbances")) parse_disturbances(m.map("disturbances"), s, signals);
  m.allow("disturbances");
  if (m.has("sensors")) {
    s.sensors = parse_sensors(m.map("sensors"), signals);
    warn_unread_sensors(s);
  }
  m.allow("sensors");
  if (m.has("specs")) s.specs = parse_specs(m, s);
  m.allow("specs");
  if (m.has("events")) {
    if (s.discrete_plant) m.fail("events", "does not apply to a discrete plant (no root finding)");
    s.events = parse_events(m);
  }
  m.allow("events");
  if (m.has("compare")) s.compare = parse_compare(m.map("compare"));
  m.allow("compare");
  if (m.has("sweep")) s.sweep = parse_sweep_section(m.map("sweep"));
  m.allow("sweep");
  m.reject_unknown_keys();
  return s;
}

}  // namespace cosim
