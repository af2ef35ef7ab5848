// Controller type `plugin`: a discrete controller compiled as a shared library and loaded
// at run time through the C entry point of cosim/plugin.h (docs/plugins.md). Keys: library,
// symbol, optionally states (the plant states it samples, in its order; by default it reads
// the measured output), and the plugin's own parameters, passed to it as JSON. It gives
// the commands its struct's command_count says, which must be as many as the scenario's
// `commands` (make_controller checks).
#pragma once

#include <algorithm>
#include <array>
#include <string>

#include "cosim/controllers/controller_registry.hpp"
#include "cosim/engine/discrete_controller.hpp"
#include "cosim/plugin.h"

namespace cosim {

class PluginController final : public DiscreteController {
 public:
  // Takes over an instance the plugin created at this host's ABI version; `label` names
  // it in messages, `description` is what describe() reports.
  PluginController(std::string label, const cosim_plugin_controller& plugin,
                   nlohmann::json description);
  ~PluginController() override;
  PluginController(const PluginController&) = delete;
  PluginController& operator=(const PluginController&) = delete;

  std::size_t measurement_count() const override { return plugin_.measurement_count; }
  // 0 (the zero-filled struct left as it was) counts as 1 (plugin.h).
  std::size_t command_count() const override {
    return std::max<std::size_t>(1, plugin_.command_count);
  }
  // Both throw SimulationError with the plugin's message when its update fails: the run
  // stops at that tick.
  double update(double reference, std::span<const double> measurements) override;
  void update_commands(double reference, std::span<const double> measurements,
                       std::span<double> commands) override;
  nlohmann::json describe() const override { return description_; }

 private:
  std::string label_;
  cosim_plugin_controller plugin_;
  nlohmann::json description_;
  std::array<char, 1024> error_{};  // handed to every call, so a tick allocates nothing
};

ControllerBuild make_plugin_controller(ControllerContext& context);

}  // namespace cosim
