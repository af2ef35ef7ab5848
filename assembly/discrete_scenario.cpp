#include "cosim/assembly/discrete_scenario.hpp"

#include "cosim/controllers/transfer_function_controller.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"
#include "cosim/lti/deadbeat.hpp"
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

TransferFunction tf_of(ParameterMap& m, double period_s) {
  const Eigen::VectorXd num = to_eigen(m.numbers("num"));
  const Eigen::VectorXd den = to_eigen(m.numbers("den"));
  try {
    return make_transfer_function(num, den, period_s);
  } catch (const InputError& e) {
    m.fail_here(e.what());
  }
}

}  // namespace

DiscreteScenario::DiscreteScenario(const Scenario& s)
    : period_s_(s.discrete_plant->sample_period_s()),
      samples_(sample_index(s.duration_s, period_s_) + 1) {
  BuiltPlant built = build_plant(*s.discrete_plant);
  plant_tf_ = built.tf;
  plant_ss_ = built.ss;
  plant_ = std::move(built.plant);
  if (s.controller) {
    ParameterMap p = s.controller->parameters;
    if (s.controller->type == "transfer_function") {
      controller_tf_ = tf_of(p, period_s_);
    } else if (s.controller->type == "deadbeat") {
      ParameterMap w = p.map("closed_loop");
      desired_ = tf_of(w, period_s_);
      w.reject_unknown_keys();
      try {
        controller_tf_ = design_deadbeat(plant_tf_, *desired_).controller;
      } catch (const InputError& e) {
        p.fail("closed_loop", e.what());
      }
    } else {
      p.fail("type", "unknown controller type '" + s.controller->type +
                         "' for a discrete plant (known: transfer_function, deadbeat)");
    }
    p.reject_unknown_keys();
    try {
      controller_ =
          std::make_unique<TransferFunctionController>(controller_tf_->num, controller_tf_->den);
    } catch (const InputError& e) {
      p.fail_here(e.what());
    }
    description_ = controller_->describe();
    description_["period"] = period_s_;
    if (desired_) {
      description_["design"] = {
          {"method", "deadbeat"},
          {"closed_loop", {{"num", to_vector(desired_->num)}, {"den", to_vector(desired_->den)}}}};
    }
    loop_poles_ = unity_feedback_loop_poles(*controller_tf_, plant_tf_);
    description_["closed_loop_poles"] = loop_poles_->to_json();
  }
  if (controller_ && plant_->has_direct_feedthrough()) {
    throw InputError(
        s.discrete_plant->location +
        ": the plant has direct feedthrough (b_0 or D not 0) and the controller closes "
        "a loop around it: y(k) would depend on u(k), which depends on y(k)");
  }
  loop_ = located(s.file + ": setpoint", [&] {
    return discrete_plant_loop(*plant_, controller_.get(), s.setpoint, period_s_, samples_);
  });
}

}  // namespace cosim
