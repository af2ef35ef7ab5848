#include "cosim/assembly/discrete_scenario.hpp"

#include <algorithm>

#include "cosim/assembly/controller_factory.hpp"
#include "cosim/core/error.hpp"
#include "cosim/lti/difference_equation.hpp"

namespace cosim {

namespace {

// Runs `build`, reporting its InputError (an lti reason) at the spec's location.
template <typename F>
auto located(const std::string& location, F build) {
  try {
    return build();
  } catch (const InputError& e) {
    throw InputError(location + ": " + e.what());
  }
}

struct BuiltPlant {
  TransferFunction tf;
  std::optional<StateSpace> ss;
  std::unique_ptr<DiscretePlant> plant;
};

BuiltPlant build_plant(const DiscretePlantSpec& p) {
  const double T = p.sample_period_s();
  using Kind = DiscretePlantSpec::Kind;
  BuiltPlant b;
  if (p.kind == Kind::state_space) {
    b.ss = StateSpace{p.A, p.B, p.C, p.D, T};
    b.tf = located(p.location, [&] { return to_transfer_function(*b.ss); });
    b.plant = std::make_unique<StateSpacePlant>(p.A, p.B.col(0), p.C.row(0), p.D(0, 0), p.x0);
    return b;
  }
  b.tf = located(p.location, [&] {
    if (p.kind == Kind::forward_difference)
      return to_transfer_function(ForwardDifferenceEquation{p.first, p.second}, T);
    if (p.kind == Kind::delay_difference)
      return to_transfer_function(DelayDifferenceEquation{p.first, p.second}, T);
    return make_transfer_function(p.first, p.second, T);
  });
  // The recursion of the equation as written (delay form), or of G's delay form.
  const DelayDifferenceEquation d =
      p.kind == Kind::delay_difference
          ? DelayDifferenceEquation{p.first, p.second}
          : located(p.location, [&] { return to_delay_difference_equation(b.tf); });
  b.plant = std::make_unique<DifferenceEquationPlant>(d.y_coefficients, d.u_coefficients, p.past_y,
                                                      p.past_u, p.initial_y);
  return b;
}

}  // namespace

DiscreteScenario::DiscreteScenario(const Scenario& s, const ControllerRegistry& controllers)
    : period_s_(s.discrete_plant->sample_period_s()),
      samples_(sample_index(s.duration_s, period_s_) + 1) {
  BuiltPlant built = build_plant(*s.discrete_plant);
  plant_tf_ = built.tf;
  plant_ss_ = built.ss;
  plant_ = std::move(built.plant);
  if (s.controller) {
    const StateSpace model =
        plant_ss_ ? *plant_ss_
                  : located(s.discrete_plant->location, [&] { return to_state_space(plant_tf_); });
    const ControlledPlant controlled{plant_->state_names(), std::nullopt, model, plant_tf_};
    ControllerBuild b = make_controller(*s.controller, controlled, controllers);
    ParameterMap p = s.controller->parameters;
    if (b.analog_c_of_s) {
      p.fail("discretize",
             "a discrete plant runs sample by sample: there is no continuous time "
             "for an analog controller (discretize: none) to run in");
    }
    const bool reads_output_only = std::all_of(
        b.samplers.begin(), b.samplers.end(),
        [](const Sampler& m) { return m.source() == Sampler::Source::measured_output; });
    if (b.samplers.size() != 1 || !reads_output_only) {
      p.fail("type", "controller type '" + s.controller->type +
                         "' samples more than the plant's output; a discrete plant's loop "
                         "feeds back y(k) only");
    }
    controller_ = std::move(b.controller);
    if (const std::optional<ControlLaw> law = controller_->control_law()) {
      controller_tf_ = law->error_feedback;
    }
    description_ = controller_->describe();
    description_["period"] = period_s_;
    if (!b.design.is_null()) description_["design"] = b.design;
  }
  if (controller_ && plant_->has_direct_feedthrough()) {
    throw InputError(
        s.discrete_plant->location +
        ": the plant has direct feedthrough (b_0 or D not 0) and the controller closes "
        "a loop around it: y(k) would depend on u(k), which depends on y(k)");
  }
  loop_ = located(s.file + ": setpoint", [&] {
    return std::make_unique<DiscreteLoop>(*plant_, controller_.get(), s.setpoint, period_s_,
                                          samples_);
  });
}

}  // namespace cosim
