#include "assembly/controller_section.hpp"

#include <algorithm>

#include "assembly/scenario_time.hpp"
#include "assembly/signal_name.hpp"
#include "assembly/task_timing_spec.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

double ticks_of(const ControllerSpec& c, double duration_s) {
  return c.offset_s > duration_s ? 0.0 : ticks_over(duration_s - c.offset_s, c.period_s);
}

HoldKind parse_hold(ParameterMap& m) {
  const std::string name = m.optional_string("hold").value_or("zoh");
  for (const HoldKind kind : {HoldKind::zero_order, HoldKind::first_order, HoldKind::triangle}) {
    if (name == hold_name(kind)) return kind;
  }
  m.fail("hold", "unknown hold '" + name + "' (known: zoh, foh, triangle)");
}

// The keys every controller has. drives_plant: it writes the plant input `command` (by
// default the first of plant.inputs); else it writes the plant input `command` when given,
// and its output may be another controller's reference.
ControllerSpec parse_common(ParameterMap m, const Scenario& s, bool drives_plant) {
  ControllerSpec c{m.string("type"),
                   time_span(m, "period"),
                   0.0,
                   0.0,
                   {},
                   m,
                   {},
                   {},
                   {},
                   {},
                   HoldKind::zero_order,
                   {}};
  if (m.has("offset")) c.offset_s = time_point(m, "offset");
  if (m.has("delay")) c.delay_s = time_point(m, "delay");
  m.allow("offset");
  m.allow("delay");
  if (c.delay_s >= c.period_s) m.fail("delay", "the computation delay must be below the period");
  if (m.has("execution")) {
    if (m.has("delay")) {
      m.fail("execution", "its min is the computation delay: give execution or delay, not both");
    }
    const ExecutionSpec e = parse_execution_time(m.map("execution"), c.period_s);
    c.delay_s = e.min_s;
    c.execution = e.spread;
  }
  m.allow("execution");
  if (m.has("jitter")) c.jitter = parse_tick_jitter(m.map("jitter"), c.period_s, c.delay_s);
  m.allow("jitter");
  m.require_within("period", Limit::controller_ticks, ticks_of(c, s.duration_s),
                   "controller ticks (duration " + time_text(s.duration_s) + " s / period " +
                       time_text(c.period_s) + " s + 1)");
  if (m.has("commands")) {
    if (m.has("command")) m.fail("commands", "give command or commands, not both");
    std::vector<std::string> commands = m.strings("commands");
    if (commands.size() < 2) {
      m.fail("commands",
             "lists the plant inputs of a controller with several commands, two or "
             "more (for one, give command)");
    }
    for (std::size_t i = 0; i < commands.size(); ++i) {
      if (!s.plant.has_input(commands[i])) {
        m.fail("commands", "'" + commands[i] + "' is not one of plant.inputs");
      }
      if (std::find(commands.begin(), commands.begin() + static_cast<std::ptrdiff_t>(i),
                    commands[i]) != commands.begin() + static_cast<std::ptrdiff_t>(i)) {
        m.fail("commands", "'" + commands[i] + "' is listed twice");
      }
    }
    c.command = commands.front();
    c.further_commands.assign(commands.begin() + 1, commands.end());
  } else if (drives_plant || m.has("command")) {
    const std::vector<PlantInput>& inputs = s.plant.inputs;
    c.command = m.optional_string("command").value_or(inputs.empty() ? "" : inputs[0].name);
    if (!s.plant.has_input(c.command)) {
      m.fail("command", "'" + c.command + "' is not one of plant.inputs");
    }
  }
  m.allow("commands");
  c.hold = parse_hold(m);
  if (c.hold != HoldKind::zero_order && c.delay_s != 0.0) {
    m.fail("hold", "a " + std::string(hold_name(c.hold)) +
                       " hold with a computation delay is not modelled yet: give delay 0");
  }
  // A plant output; the assembly, which knows the components' outputs, checks the name.
  c.feedback = m.optional_string("feedback").value_or("");
  c.parameters = m;  // keeps the marks: the controller factory checks the rest
  return c;
}

// A controller's name is a signal's ("u.NAME" in the trace), so a word.
void check_name(ParameterMap& m, const std::string& name, const std::vector<ControllerSpec>& before,
                const Scenario& s) {
  if (!is_word(name))
    m.fail("name", "'" + name + "': a controller's name is letters, digits and '_'");
  if (name == "setpoint") m.fail("name", "'setpoint' names the scenario's set-point");
  for (const ControllerSpec& c : before) {
    if (c.name == name) m.fail("name", "'" + name + "' names a controller already");
  }
  for (const auto& [setpoint, signal] : s.setpoints) {
    if (setpoint == name) m.fail("name", "'" + name + "' names a set-point of setpoints already");
  }
}

// A plant input takes one controller's command.
void check_command(ParameterMap& m, const ControllerSpec& c,
                   const std::vector<ControllerSpec>& before) {
  const char* key = c.further_commands.empty() ? "command" : "commands";
  for (const std::string& input : c.commands()) {
    for (std::size_t i = 0; i < before.size(); ++i) {
      const std::vector<std::string> taken = before[i].commands();
      if (std::find(taken.begin(), taken.end(), input) == taken.end()) continue;
      m.fail(key, "the plant input '" + input + "' is driven by controllers." + std::to_string(i) +
                      " ('" + before[i].name +
                      "') already: an input takes one controller's command");
    }
  }
}

}  // namespace

ControllerSpec parse_controller(ParameterMap m, const Scenario& s) {
  return parse_common(std::move(m), s, true);
}

void parse_controller_list(ParameterMap& root, Scenario& s) {
  const std::vector<ParameterNode> items = root.sequence("controllers");
  if (items.empty()) root.fail("controllers", "expected a non-empty list of controllers");
  std::vector<ControllerSpec> list;
  std::vector<bool> read;  // per controller: a later one takes its output as reference
  for (std::size_t i = 0; i < items.size(); ++i) {
    ParameterMap item(items[i], root.file(), "controllers." + std::to_string(i), s.limits);
    ControllerSpec c = parse_common(item, s, i + 1 == items.size());
    ParameterMap& m = c.parameters;
    c.name = m.string("name");
    check_name(m, c.name, list, s);
    check_command(m, c, list);
    const std::string reference = m.optional_string("reference").value_or("setpoint");
    if (setpoint_index(s, reference)) {
      c.reference = reference;
    } else if (reference != "setpoint") {
      const auto source = std::find_if(
          list.begin(), list.end(), [&](const ControllerSpec& b) { return b.name == reference; });
      if (source == list.end()) {
        std::vector<std::string> known{"setpoint"};
        for (const auto& [setpoint, signal] : s.setpoints) known.push_back(setpoint);
        for (const ControllerSpec& b : list) known.push_back(b.name);
        m.fail("reference", "'" + reference +
                                "' is not a set-point or a controller listed before this one "
                                "(outer loops come first; known: " +
                                joined(known) + ")");
      }
      if (!source->further_commands.empty()) {
        m.fail("reference", "'" + reference +
                                "' gives several commands, each to a plant input: none is a "
                                "reference");
      }
      c.reference = reference;
      read[static_cast<std::size_t>(source - list.begin())] = true;
    }
    list.push_back(std::move(c));
    read.push_back(false);
  }
  for (std::size_t i = 0; i + 1 < list.size(); ++i) {
    if (read[i] || !list[i].command.empty()) continue;
    const ParameterMap& m = list[i].parameters;
    s.warnings.push_back(m.location(m.root()) + ": controllers." + std::to_string(i) + " ('" +
                         list[i].name +
                         "'): no later controller takes its output as reference, and it has "
                         "no command, so it drives nothing");
  }
  for (const auto& setpoint : s.setpoints) {
    const std::string& name = setpoint.first;
    const bool named = std::any_of(list.begin(), list.end(),
                                   [&](const ControllerSpec& c) { return c.reference == name; });
    if (!named) {
      s.warnings.push_back(root.location(root.node("setpoints")) + ": setpoints." + name +
                           ": no controller's reference names it, so nothing reads it");
    }
  }
  s.controller = std::move(list.back());
  list.pop_back();
  s.outer_controllers = std::move(list);
}

std::vector<std::string> ControllerSpec::commands() const {
  if (command.empty()) return {};
  std::vector<std::string> all{command};
  all.insert(all.end(), further_commands.begin(), further_commands.end());
  return all;
}

std::optional<std::size_t> setpoint_index(const Scenario& s, const std::string& name) {
  for (std::size_t i = 0; i < s.setpoints.size(); ++i) {
    if (s.setpoints[i].first == name) return i;
  }
  return std::nullopt;
}

std::vector<const ControllerSpec*> controllers_in_task_order(const Scenario& s) {
  std::vector<const ControllerSpec*> controllers;
  for (const ControllerSpec& c : s.outer_controllers) controllers.push_back(&c);
  if (s.controller) controllers.push_back(&*s.controller);
  return controllers;
}

double controller_ticks(const Scenario& s) {
  double ticks = 0.0;
  for (const ControllerSpec* c : controllers_in_task_order(s)) ticks += ticks_of(*c, s.duration_s);
  return ticks;
}

}  // namespace cosim
