// Component type `plugin`: a plant component compiled as a shared library and loaded at run
// time through the C entry point of cosim/plugin.h (docs/plugins.md). Keys: library,
// symbol, and the plugin's own parameters, passed to it as JSON.
//
// outputs() and derivatives() run inside the integrator and must not throw (Component), so
// a plugin that fails there is not an exception: the values of that call become NaN, which
// stops the run with the Simulator's SimulationError (CVODE cannot take the step, or the
// state or the command is not finite), and the plugin's first message is kept in failure().
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "cosim/engine/component.hpp"
#include "cosim/engine/component_registry.hpp"
#include "cosim/plugin.h"

namespace cosim {

class PluginComponent final : public Component {
 public:
  // Takes over an instance the plugin created at this host's ABI version and copies its
  // names (which must be valid: the factory checks them). `where` ("file:line: key path:
  // plugin ...") prefixes the errors of linearization(), which runs while building;
  // `parameters` is what parameters() reports.
  PluginComponent(std::string name, std::string where, const cosim_plugin_component& plugin,
                  nlohmann::json parameters);
  ~PluginComponent() override;

  std::vector<std::string> state_names() const override { return state_names_; }
  std::vector<std::string> input_names() const override { return input_names_; }
  std::vector<std::string> output_names() const override { return output_names_; }
  bool has_direct_feedthrough() const override { return plugin_.direct_feedthrough != 0; }

  void outputs(double t_s, std::span<const double> x, std::span<const double> u,
               std::span<double> y) const override;
  void derivatives(double t_s, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override;
  // The plugin's model, or without one a central difference of outputs and derivatives at
  // x = 0, u = 0 (then with a note). Throws InputError when the plugin fails.
  LinearBlock linearization() const override;
  std::string linearization_note() const override;
  // Only with the plugin's own linear model: difference quotients at 0 model no region.
  bool acts_linearly(std::span<const double> x, std::span<const double> u) const override;
  nlohmann::json parameters() const override { return parameters_; }

  // The message of the first failure of outputs() or derivatives(); empty when none.
  std::string failure() const override { return failure_.data(); }

 private:
  using ErrorBuffer = std::array<char, 1024>;
  // NaN into `values`, and the plugin's message kept when it is the first.
  void fail(std::span<double> values) const noexcept;
  LinearBlock difference_quotients() const;

  std::string where_;
  cosim_plugin_component plugin_;
  std::vector<std::string> state_names_, input_names_, output_names_;
  nlohmann::json parameters_;
  mutable ErrorBuffer error_{};    // handed to every call, so a call allocates nothing
  mutable ErrorBuffer failure_{};  // the first failure's message
};

std::unique_ptr<Component> make_plugin_component(ComponentContext& context);

}  // namespace cosim
