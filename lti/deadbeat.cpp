#include "cosim/lti/deadbeat.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/cancel_common_roots.hpp"

namespace cosim {
namespace {

// A root this close to the unit circle (relative) counts as on it.
constexpr double kUnitCircleTolerance = 1e-9;
// Leading coefficients of Wd - Wn below this fraction of Wd's and Wn's are rounding of an
// exact cancellation (W(infinity) = 1).
constexpr double kDifferenceNoise = 1e-12;

std::string number(std::complex<double> r) {
  std::ostringstream out;
  out << r.real();
  if (r.imag() != 0.0) out << (r.imag() < 0 ? " - " : " + ") << std::abs(r.imag()) << "i";
  return out.str();
}

bool is_zero(const Eigen::VectorXd& p) {
  const Eigen::VectorXd t = poly_trim(p);
  return t.size() == 1 && t[0] == 0.0;
}

void require_discrete_proper(const TransferFunction& tf, const char* name) {
  if (!tf.is_discrete()) {
    throw InputError(std::string("deadbeat design: ") + name +
                     " is continuous; the design is in z and needs discrete systems");
  }
  if (relative_degree(tf) < 0) {
    throw InputError(std::string("deadbeat design: ") + name +
                     " is improper (numerator degree above denominator degree)");
  }
}

void refuse_unstable_cancellation(const Roots& controller_roots, const Roots& plant_roots,
                                  const char* plant_root_kind, const char* remedy) {
  for (const auto r : common_roots(plant_roots, controller_roots)) {
    if (std::abs(r) >= 1.0 - kUnitCircleTolerance) {
      throw InputError(std::string("deadbeat design: W needs the controller to cancel the plant ") +
                       plant_root_kind + " " + number(r) +
                       ", on or outside the unit circle: the cancelled mode would stay in the "
                       "loop, hidden and not decaying; " +
                       remedy);
    }
  }
}

}  // namespace

Eigen::Index relative_degree(const TransferFunction& tf) {
  return poly_degree(tf.den) - poly_degree(tf.num);
}

DeadbeatDesign design_deadbeat(const TransferFunction& plant,
                               const TransferFunction& desired_closed_loop) {
  const TransferFunction p = make_transfer_function(plant.num, plant.den, plant.period_s);
  const TransferFunction w = make_transfer_function(
      desired_closed_loop.num, desired_closed_loop.den, desired_closed_loop.period_s);
  require_discrete_proper(p, "the plant P");
  require_discrete_proper(w, "the desired closed loop W");
  if (p.period_s != w.period_s) {
    throw InputError("deadbeat design: P and W have different periods (" + time_text(p.period_s) +
                     " s and " + time_text(w.period_s) + " s)");
  }
  if (is_zero(p.num)) throw InputError("deadbeat design: the plant P is zero");
  if (is_zero(w.num)) {
    throw InputError("deadbeat design: W = 0 would keep the output at zero whatever the reference");
  }
  const Eigen::Index delay = relative_degree(p);
  const Eigen::Index w_delay = relative_degree(w);
  if (w_delay < delay) {
    throw InputError("deadbeat design: W has relative degree " + std::to_string(w_delay) +
                     " but the plant delays by " + std::to_string(delay) +
                     " samples: the controller would need future errors");
  }
  // C = W / (P (1 - W)) = Wn Pd / (Pn (Wd - Wn)).
  Eigen::VectorXd w_den = w.den;
  Eigen::VectorXd w_num = Eigen::VectorXd::Zero(w_den.size());
  w_num.tail(w.num.size()) = w.num;
  const Eigen::VectorXd one_minus_w =
      poly_trim_relative(w_den - w_num, w_den.cwiseAbs() + w_num.cwiseAbs(), kDifferenceNoise);
  if (is_zero(one_minus_w)) {
    throw InputError(
        "deadbeat design: W = 1 asks for an output equal to the reference with no "
        "delay, which needs an infinite controller gain");
  }
  const Cancellation c = cancel_common_roots(make_transfer_function(
      poly_multiply(w.num, p.den), poly_multiply(p.num, one_minus_w), p.period_s));
  const TransferFunction& controller = c.reduced;
  if (relative_degree(controller) < 0) {
    throw InputError(
        "deadbeat design: the controller C = W/(P (1 - W)) is improper (numerator "
        "degree " +
        std::to_string(poly_degree(controller.num)) + " > denominator degree " +
        std::to_string(poly_degree(controller.den)) + "): it would need future errors");
  }
  refuse_unstable_cancellation(zeros(controller), poles(p), "pole",
                               "choose W so that 1 - W vanishes at that pole");
  refuse_unstable_cancellation(poles(controller), zeros(p), "zero",
                               "choose W so that W vanishes at that zero");
  return DeadbeatDesign{controller, unity_feedback(series(controller, p))};
}

}  // namespace cosim
