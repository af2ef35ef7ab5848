#include "cosim/controllers/pid_controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cosim/controllers/discretize_key.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/discretize.hpp"

namespace cosim {

namespace {

using Part = PidController::FirstOrderPart;

[[noreturn]] void fail(const std::string& reason) { throw InputError("pid: " + reason); }

void check(const PidParameters& p) {
  const auto finite = [](const char* name, double value) {
    if (!std::isfinite(value)) fail(std::string(name) + " must be finite");
  };
  finite("Kp", p.Kp);
  finite("Ki", p.Ki);
  finite("Kd", p.Kd);
  finite("Tf", p.Tf_s);
  if (p.Kd != 0.0 && !(p.Tf_s > 0.0)) {
    fail("the derivative filter needs Tf > 0 [s] when Kd != 0 (got " + time_text(p.Tf_s) + ")");
  }
  if (!(p.period_s > 0.0) || !std::isfinite(p.period_s)) fail("the period must be > 0 [s]");
  if (std::isnan(p.u_min) || std::isnan(p.u_max) || !(p.u_min < p.u_max)) {
    fail("the output limits need u_min < u_max (got " + number_text(p.u_min) + ", " +
         number_text(p.u_max) + ")");
  }
  // Kd s/(Tf s + 1) = Kd/Tf - (Kd/Tf^2)/(s + 1/Tf): its impulse response starts with a Dirac
  // of weight Kd/Tf, which samples of h(kT) cannot represent.
  if (p.method == DiscretizationMethod::impulse && p.Kd != 0.0) {
    fail(
        "impulse invariance cannot discretize the derivative part Kd s/(Tf s + 1): it has a "
        "direct feedthrough Kd/Tf (a Dirac in its impulse response); use another method, or "
        "Kd = 0");
  }
}

// c2d of one part: every method maps a first-order C(s) to a first-order C(z).
Part discretize(const TransferFunction& c_of_s, const PidParameters& p) {
  const TransferFunction cz = c2d(c_of_s, p.period_s, p.method, p.prewarp_rad_s);
  if (cz.den.size() != 2 || cz.num.size() > 2) {
    throw Error("pid: c2d (" + std::string(to_string(p.method)) +
                ") did not return a first-order part");
  }
  const double b0 = cz.num.size() == 2 ? cz.num[0] : 0.0;
  return {b0, cz.num[cz.num.size() - 1], cz.den[1]};
}

// The part's C(z) = (b0 z + b1)/(z + a1), as transfer functions are reported elsewhere.
nlohmann::json to_json(const Part& part) {
  return {{"num", {part.b0, part.b1}}, {"den", {1.0, part.a1}}};
}

// a + (b0 z + b1)/(z + a1) as num/den.
void add_part(Eigen::VectorXd& num, Eigen::VectorXd& den, const Part& part) {
  const Eigen::Vector2d part_num(part.b0, part.b1);
  const Eigen::Vector2d part_den(1.0, part.a1);
  num = poly_add(poly_multiply(num, part_den), poly_multiply(part_num, den));
  den = poly_multiply(den, part_den);
}

}  // namespace

PidController::PidController(const PidParameters& parameters) : parameters_(parameters) {
  check(parameters_);
  const PidParameters& p = parameters_;
  if (p.Ki != 0.0) {
    integral_part_ = discretize(
        make_transfer_function(Eigen::VectorXd::Constant(1, p.Ki), Eigen::Vector2d(1.0, 0.0)), p);
  }
  if (p.Kd != 0.0) {
    derivative_part_ = discretize(
        make_transfer_function(Eigen::Vector2d(p.Kd, 0.0), Eigen::Vector2d(p.Tf_s, 1.0)), p);
  }
}

double PidController::update(double reference, std::span<const double> measurement) {
  const double e = reference - measurement[0];
  const double proportional = parameters_.Kp * e;
  derivative_ = derivative_part_.next(derivative_, e, e_previous_);
  const double integral_candidate = integral_part_.next(integral_, e, e_previous_);
  e_previous_ = e;

  // Saturated is judged with the integral held, so that an unsaturated tick always integrates.
  const double held = proportional + integral_ + derivative_;
  const bool winds_up = (held >= parameters_.u_max && integral_candidate > integral_) ||
                        (held <= parameters_.u_min && integral_candidate < integral_);
  if (!winds_up) integral_ = integral_candidate;
  return std::clamp(proportional + integral_ + derivative_, parameters_.u_min, parameters_.u_max);
}

nlohmann::json PidController::describe() const {
  const PidParameters& p = parameters_;
  nlohmann::json d = {{"type", "pid"},
                      {"Kp", p.Kp},
                      {"Ki", p.Ki},
                      {"Kd", p.Kd},
                      {"method", std::string(to_string(p.method))},
                      {"integral", p.Ki != 0.0 ? to_json(integral_part_) : nullptr},
                      {"derivative", p.Kd != 0.0 ? to_json(derivative_part_) : nullptr},
                      {"anti_windup", "clamping"}};
  if (p.Kd != 0.0) d["Tf"] = p.Tf_s;
  if (p.prewarp_rad_s > 0.0) d["prewarp"] = p.prewarp_rad_s;
  if (std::isfinite(p.u_min)) d["u_min"] = p.u_min;
  if (std::isfinite(p.u_max)) d["u_max"] = p.u_max;
  return d;
}

TransferFunction PidController::transfer_function() const {
  Eigen::VectorXd num = Eigen::VectorXd::Constant(1, parameters_.Kp);
  Eigen::VectorXd den = Eigen::VectorXd::Ones(1);
  if (parameters_.Ki != 0.0) add_part(num, den, integral_part_);
  if (parameters_.Kd != 0.0) add_part(num, den, derivative_part_);
  return make_transfer_function(num, den, parameters_.period_s);
}

// Parameter errors of the PID itself (Tf with Kd, the limits, impulse on the derivative)
// are reported at the controller mapping.
ControllerBuild make_pid_controller(ControllerContext& context) {
  ParameterMap& p = context.parameters;
  PidParameters pid;
  pid.Kp = p.number("Kp");
  pid.Ki = p.number_or("Ki", 0.0);
  pid.Kd = p.number_or("Kd", 0.0);
  if (p.has("Tf")) pid.Tf_s = p.positive_number("Tf");
  p.allow("Tf");
  pid.u_min = p.number_or("u_min", pid.u_min);
  pid.u_max = p.number_or("u_max", pid.u_max);
  const DiscretizeKey d = parse_discretize_key(p, false);
  pid.method = *d.method;
  pid.prewarp_rad_s = d.prewarp_rad_s;
  pid.period_s = context.period_s;
  ControllerBuild b = output_feedback(p, [&] { return std::make_unique<PidController>(pid); });
  b.design = {{"method", std::string(to_string(pid.method))}};
  return b;
}

}  // namespace cosim
