// Power converter as a first-order lag, tau du/dt + u = sat(v): the actuator of the
// antenna loop. Optional voltage limits clamp the commanded voltage v (the stage
// cannot deliver more than its supply); the linear model is the unlimited lag.
#pragma once

#include <optional>

#include "cosim/engine/component.hpp"
#include "cosim/engine/component_registry.hpp"

namespace cosim {

struct ConverterParameters {
  double tau_s = 0.0;             // time constant, > 0
  std::optional<double> v_min_V;  // lower voltage limit
  std::optional<double> v_max_V;  // upper voltage limit
};

class Converter final : public Component {
 public:
  // Throws InputError for tau <= 0 or v_min >= v_max.
  Converter(std::string name, const ConverterParameters& p);

  std::vector<std::string> state_names() const override { return {"u"}; }
  std::vector<std::string> input_names() const override { return {"v"}; }
  std::vector<std::string> output_names() const override { return {"u"}; }
  bool has_direct_feedthrough() const override { return false; }
  void outputs(double t_s, std::span<const double> x, std::span<const double> u,
               std::span<double> y) const override;
  void derivatives(double t_s, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override;
  LinearBlock linearization() const override;
  std::string linearization_note() const override;
  bool acts_linearly(std::span<const double> x, std::span<const double> u) const override;
  nlohmann::json parameters() const override;

 private:
  ConverterParameters p_;
};

// The factory of type "converter": tau [s], optional v_min, v_max [V].
std::unique_ptr<Component> make_converter(ComponentContext& context);

}  // namespace cosim
