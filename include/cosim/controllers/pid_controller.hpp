// A discrete PID on the error e = r - y (y the measured output):
//   C(s) = Kp + Ki/s + Kd s/(Tf s + 1),
// whose integral part Ki/s and filtered derivative part Kd s/(Tf s + 1) are each
// discretized by the lti c2d with one DiscretizationMethod into a first-order part:
// I(z) = (b0 z + b1)/(z + a1), D(z) = (d0 z + d1)/(z + c1), both run in direct form I
// (the integral's own output is its state, which clamping needs to hold). The output
// u = P + I + D is limited to [u_min, u_max] with anti-windup by clamping (conditional
// integration); update() applies, on every tick k:
//   P(k) = Kp e(k), D(k) = -c1 D(k-1) + d0 e(k) + d1 e(k-1)
//   I_c  = -a1 I(k-1) + b0 e(k) + b1 e(k-1)    the integral this tick would give
//   v    = P(k) + I(k-1) + D(k)                the output with the integral held
//   I(k) = I(k-1) when v >= u_max and I_c > I(k-1), or v <= u_min and I_c < I(k-1)
//          (the output is saturated and integrating would drive it further in);
//   I(k) = I_c otherwise (so the integral overshoots the limit by at most one tick's step);
//   u(k) = clamp(P(k) + I(k) + D(k), u_min, u_max).
// The derivative part and the error history advance on every tick, saturated or not.
#pragma once

#include <limits>

#include "cosim/controllers/controller_registry.hpp"
#include "cosim/engine/discrete_controller.hpp"
#include "cosim/lti/discretization_method.hpp"
#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct PidParameters {
  double Kp = 0.0;
  double Ki = 0.0;        // per s
  double Kd = 0.0;        // s
  double Tf_s = 0.0;      // derivative filter time constant; > 0 when Kd != 0, unused otherwise
  double period_s = 0.0;  // sample period T
  DiscretizationMethod method = DiscretizationMethod::tustin;
  double prewarp_rad_s = 0.0;                               // for method tustin_prewarp
  double u_min = -std::numeric_limits<double>::infinity();  // units of u
  double u_max = std::numeric_limits<double>::infinity();
};

class PidController final : public DiscreteController {
 public:
  // Throws InputError for a non-finite gain or Tf, Tf <= 0 with Kd != 0, a period that is
  // not positive, u_min >= u_max (or NaN), and a method that cannot discretize a part:
  // impulse invariance on the derivative part (Kd != 0), which has a direct feedthrough.
  explicit PidController(const PidParameters& parameters);

  std::size_t measurement_count() const override { return 1; }
  double update(double reference, std::span<const double> measurement) override;
  nlohmann::json describe() const override;
  std::optional<ControlLaw> control_law() const override {
    return ControlLaw{transfer_function(), {}, {}, parameters_.u_min, parameters_.u_max};
  }

  // The unlimited controller Kp + I(z) + D(z) as one C(z), for the loop's linear model.
  TransferFunction transfer_function() const;
  // The integral part's state I(k) after the last update.
  double integral() const { return integral_; }

  // One part in z: (b0 z + b1) / (z + a1); all zero for an absent part (Ki or Kd = 0).
  struct FirstOrderPart {
    double b0 = 0.0;
    double b1 = 0.0;
    double a1 = 0.0;
    double next(double previous_output, double e, double e_previous) const {
      return -a1 * previous_output + b0 * e + b1 * e_previous;
    }
  };

 private:
  PidParameters parameters_;
  FirstOrderPart integral_part_;
  FirstOrderPart derivative_part_;
  double integral_ = 0.0;    // I(k-1) before an update, I(k) after
  double derivative_ = 0.0;  // D(k-1) before an update, D(k) after
  double e_previous_ = 0.0;  // e(k-1); 0 before the first tick (the controller starts at rest)
};

// Controller type `pid`: Kp, Ki [1/s], Kd [s], Tf [s], u_min, u_max, discretize (a method).
ControllerBuild make_pid_controller(ControllerContext& context);

}  // namespace cosim
