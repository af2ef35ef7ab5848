#include "cosim/assembly/plugin_controller.hpp"

#include <memory>

#include "assembly/plugin_entry.hpp"
#include "assembly/plugin_parameters.hpp"
#include "cosim/core/error.hpp"

namespace cosim {

PluginController::PluginController(std::string label, const cosim_plugin_controller& plugin,
                                   nlohmann::json description)
    : label_(std::move(label)), plugin_(plugin), description_(std::move(description)) {}

PluginController::~PluginController() { plugin_.destroy(plugin_.instance); }

double PluginController::update(double reference, std::span<const double> measurements) {
  double command = 0.0;
  update_commands(reference, measurements, {&command, 1});
  return command;
}

void PluginController::update_commands(double reference, std::span<const double> measurements,
                                       std::span<double> commands) {
  const std::int32_t status =
      plugin_.update(plugin_.instance, reference, measurements.data(),
                     static_cast<std::uint32_t>(measurements.size()), commands.data(),
                     error_.data(), static_cast<std::uint32_t>(error_.size()));
  if (status != COSIM_PLUGIN_OK) {
    throw SimulationError("controller " + label_ + ": update failed: " + plugin_message(error_));
  }
}

namespace {

// The samplers of `states` (plant states, read exactly), or of the measured output.
std::vector<Sampler> plugin_samplers(ParameterMap& p, const ControlledPlant& plant) {
  std::vector<Sampler> samplers;
  if (!p.has("states")) {
    samplers.emplace_back(Sampler::Source::measured_output, 0);
    return samplers;
  }
  return state_samplers(p, "states", plant.state_names);
}

}  // namespace

ControllerBuild make_plugin_controller(ControllerContext& context) {
  ParameterMap& p = context.parameters;
  const PluginEntry entry = find_plugin_entry(p);
  ControllerBuild b;
  b.samplers = plugin_samplers(p, context.plant);
  // What the controller section and this factory read; the rest is the plugin's.
  const nlohmann::json parameters = plugin_parameters(
      p, {"type", "library", "symbol", "name", "period", "offset", "delay", "execution", "jitter",
          "hold", "reference", "feedback", "command", "commands", "states"});

  cosim_plugin_controller plugin{};
  std::array<char, 1024> error{};
  const auto create = reinterpret_cast<cosim_plugin_create_controller>(entry.address);
  const std::int32_t status =
      create(COSIM_PLUGIN_ABI_VERSION, json_text(parameters).c_str(), context.period_s, &plugin,
             error.data(), static_cast<std::uint32_t>(error.size()));
  check_plugin_created(p, entry, plugin.abi_version, status, error);
  if (plugin.destroy == nullptr) p.fail("symbol", entry.label() + " gave no destroy function");
  const nlohmann::json description{{"type", "plugin"},
                                   {"library", entry.library},
                                   {"symbol", entry.symbol},
                                   {"parameters", parameters}};
  b.controller = std::make_unique<PluginController>(entry.label(), plugin, description);
  if (plugin.update == nullptr) p.fail("symbol", entry.label() + " gave no update function");
  if (plugin.measurement_count != b.samplers.size()) {
    p.fail(p.has("states") ? "states" : "symbol",
           entry.label() + " reads " + std::to_string(plugin.measurement_count) +
               " measurements; the scenario gives it " + std::to_string(b.samplers.size()) +
               (p.has("states") ? ""
                                : " (the measured output; list the plant states it reads in "
                                  "states)"));
  }
  return b;
}

}  // namespace cosim
