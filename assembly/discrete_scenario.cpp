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
  // The loop: y(k) of the plant's only output fed back to its only input (engine/simulator.hpp,
  // "Discrete plants"); no sensor model, so y_meas = y.
  constexpr std::size_t kInput = 0, kOutput = 0;
  loop_ = std::make_unique<Simulator>(*plant_, period_s_, samples_);
  loop_->set_output(kOutput, nullptr);
  loop_->set_command_input(kInput);
  std::unique_ptr<DiscreteController> controller;
  if (s.controller) {
    const StateSpace model =
        plant_ss_ ? *plant_ss_
                  : located(s.discrete_plant->location, [&] { return to_state_space(plant_tf_); });
    const ControlledPlant controlled{plant_->state_names(), std::nullopt, model, plant_tf_, ""};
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
    controller = std::move(b.controller);
    if (const std::optional<ControlLaw> law = controller->control_law()) {
      controller_tf_ = law->error_feedback;
    }
    description_ = controller->describe();
    description_["period"] = period_s_;
    if (!b.design.is_null()) description_["design"] = b.design;
  }
  // Impulses of the set-point must fall on samples; a loop cannot be closed around a plant
  // with direct feedthrough (the engine refuses both; these say where in the scenario).
  located(s.file + ": setpoint", [&] {
    loop_->set_reference(s.setpoint);
    if (!controller) loop_->add_input_signal(kInput, s.setpoint);
    return 0;
  });
  if (controller) {
    located(s.discrete_plant->location, [&] {
      loop_->add_control_task({PeriodicTask(seconds_to_simtime(period_s_), 0),
                               0,
                               std::move(controller),
                               {Sampler(Sampler::Source::output, kOutput)},
                               kInput});
      return 0;
    });
  }
}

}  // namespace cosim
