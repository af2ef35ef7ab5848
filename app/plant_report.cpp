#include "app/plant_report.hpp"

#include <algorithm>

#include "app/lti_json.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/models/builtin_units.hpp"

namespace cosim {

namespace {

using nlohmann::json;

json unit_json(const std::string& unit) { return unit.empty() ? json(nullptr) : json(unit); }

// "rotor.theta" of a plant of these components: the unit of rotor's port theta.
json signal_unit(const PlantSpec& plant, const std::string& signal) {
  const auto dot = signal.find('.');
  const std::string component = signal.substr(0, dot);
  const auto spec = std::find_if(plant.components.begin(), plant.components.end(),
                                 [&](const ComponentSpec& c) { return c.name == component; });
  if (spec == plant.components.end() || dot == std::string::npos) return nullptr;
  return unit_json(builtin_port_unit(spec->type, signal.substr(dot + 1)));
}

json components_json(const ScenarioRun& run) {
  json components = json::array();
  for (const ComponentSpec& spec : run.scenario().plant.components) {
    const auto built =
        std::find_if(run.plant().components().begin(), run.plant().components().end(),
                     [&](const auto& c) { return c->name() == spec.name; });
    const json parameters =
        built == run.plant().components().end() ? json::object() : (*built)->parameters();
    json units = json::object();
    for (const auto& [name, value] : parameters.items()) {
      const std::string unit = builtin_parameter_unit(spec.type, name);
      if (!unit.empty()) units[name] = unit;
    }
    components.push_back(
        {{"name", spec.name}, {"type", spec.type}, {"parameters", parameters}, {"units", units}});
  }
  return components;
}

}  // namespace

json plant_report(const ScenarioRun& run) {
  const Scenario& s = run.scenario();
  if (const DiscreteScenario* d = run.discrete()) {
    // Without a period, time counts samples.
    // Signals of a difference equation: the units are the user's.
    return {{"output", {{"signal", "y"}, {"unit", nullptr}}},
            {"command", {{"input", "u"}, {"unit", nullptr}}},
            {"transfer_function", transfer_function_json(d->plant())},
            {"time_unit", s.discrete_plant->period_s ? "s" : "samples"}};
  }
  const std::string& command = run.linear_loop().command;
  const auto input = std::find_if(s.plant.inputs.begin(), s.plant.inputs.end(),
                                  [&](const PlantInput& in) { return in.name == command; });
  const std::string drives = input == s.plant.inputs.end() ? std::string() : input->to;
  json connections = json::array();
  for (const auto& c : s.plant.connections) {
    connections.push_back(c.value.from + " -> " + c.value.to);
  }
  return {
      {"output",
       {{"signal", s.plant.output.value}, {"unit", signal_unit(s.plant, s.plant.output.value)}}},
      {"command", {{"input", command}, {"drives", drives}, {"unit", signal_unit(s.plant, drives)}}},
      {"components", components_json(run)},
      {"connections", connections}};
}

std::string plant_unit(const json& plant, const char* role) {
  if (!plant.is_object() || !plant.contains(role)) return "";
  const json& unit = plant[role].value("unit", json());
  return unit.is_string() ? unit.get<std::string>() : "";
}

std::string signal_label(const json& plant, const char* role, const char* symbol) {
  std::string label = std::string(role) + " " + symbol;
  if (!plant.is_object() || !plant.contains(role)) return label;
  const json& signal = plant[role];
  const std::string name = signal.value(signal.contains("signal") ? "signal" : "input", "");
  if (!name.empty() && name != symbol) label += " = " + name;
  const std::string unit = plant_unit(plant, role);
  return label + (unit.empty() ? " (unit not given)" : " [" + unit + "]");
}

}  // namespace cosim
