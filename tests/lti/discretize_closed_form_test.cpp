// Every c2d method on first- and second-order systems against the discrete transfer functions
// worked out by hand (derivations in the comments), through both the transfer-function and
// the state-space paths.
#include <cmath>

#include <catch2/catch.hpp>

#include "cosim/lti/discretize.hpp"
#include "tests/lti/lti_test_support.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

// The formulas are evaluated in double precision and the methods use expm (Pade, ~1e-15
// relative) or exact substitutions; 1e-12 relative leaves margin for the root/ss round trips.
constexpr double kClosedForm = 1e-12;

// c2d through the transfer function and through its state-space realization, both compared
// to the expected num/den.
void check_both_paths(const TransferFunction& h, double T, DiscretizationMethod method,
                      const Eigen::VectorXd& num, const Eigen::VectorXd& den, double w0 = 0.0) {
  INFO("method " << cosim::to_string(method));
  const TransferFunction via_tf = cosim::c2d(h, T, method, w0);
  CHECK(via_tf.period_s == T);
  CHECK(coefficient_error(via_tf.num, num) < kClosedForm);
  CHECK(coefficient_error(via_tf.den, den) < kClosedForm);
  const TransferFunction via_ss =
      cosim::to_transfer_function(cosim::c2d(cosim::to_state_space(h), T, method, w0));
  CHECK(coefficient_error(via_ss.num, num) < kClosedForm);
  CHECK(coefficient_error(via_ss.den, den) < kClosedForm);
}

}  // namespace

TEST_CASE("c2d of a/(s+a) matches the hand-worked formulas", "[lti][c2d]") {
  const double a = 2.0;
  const double T = 0.1;
  const double e = std::exp(-a * T);
  const TransferFunction h = tf({a}, {1.0, a});

  // ZOH: (1 - e)/(z - e).
  check_both_paths(h, T, DiscretizationMethod::zoh, vec({1.0 - e}), vec({1.0, -e}));
  // FOH: ((z-1)^2/(T z)) Z{a/(s^2 (s+a))} = ((aT - 1 + e) z + (1 - e - aT e)) / (aT (z - e)).
  check_both_paths(h, T, DiscretizationMethod::foh,
                   vec({(a * T - 1.0 + e) / (a * T), (1.0 - e - a * T * e) / (a * T)}),
                   vec({1.0, -e}));
  // Impulse: h(t) = a e^(-a t), h_d[k] = T a e^(-a k T), so H(z) = a T z / (z - e).
  check_both_paths(h, T, DiscretizationMethod::impulse, vec({a * T, 0.0}), vec({1.0, -e}));
  // Tustin: a (z+1) / ((2/T)(z-1) + a (z+1)) = aT (z+1) / ((2 + aT) z + (aT - 2)).
  check_both_paths(h, T, DiscretizationMethod::tustin,
                   vec({a * T / (2.0 + a * T), a * T / (2.0 + a * T)}),
                   vec({1.0, (a * T - 2.0) / (2.0 + a * T)}));
  // Prewarp at w0 = 10 rad/s: k = w0/tan(w0 T/2), a (z+1) / ((k + a) z + (a - k)).
  const double w0 = 10.0;
  const double k = w0 / std::tan(w0 * T / 2.0);
  check_both_paths(h, T, DiscretizationMethod::tustin_prewarp, vec({a / (k + a), a / (k + a)}),
                   vec({1.0, (a - k) / (a + k)}), w0);
  // Forward Euler: a / ((z-1)/T + a) = aT / (z - (1 - aT)).
  check_both_paths(h, T, DiscretizationMethod::forward_euler, vec({a * T}),
                   vec({1.0, a * T - 1.0}));
  // Backward Euler: a / ((z-1)/(T z) + a) = aT z / ((1 + aT) z - 1).
  check_both_paths(h, T, DiscretizationMethod::backward_euler, vec({a * T / (1.0 + a * T), 0.0}),
                   vec({1.0, -1.0 / (1.0 + a * T)}));
  // Matched: pole e, one zero at infinity kept there, gain k_d/(1 - e) = 1: same as ZOH.
  check_both_paths(h, T, DiscretizationMethod::matched, vec({1.0 - e}), vec({1.0, -e}));
}

TEST_CASE("c2d of wn^2/(s^2 + 2 zeta wn s + wn^2) by substitution", "[lti][c2d]") {
  const double wn = 3.0;
  const double zeta = 0.4;
  const double T = 0.05;
  const TransferFunction h = tf({wn * wn}, {1.0, 2.0 * zeta * wn, wn * wn});
  const double w2 = wn * wn;
  const double bw = 2.0 * zeta * wn;

  // Tustin, c = 2/T: num wn^2 (z+1)^2, den c^2 (z-1)^2 + bw c (z^2 - 1) + wn^2 (z+1)^2.
  {
    const double c = 2.0 / T;
    const double d0 = c * c + bw * c + w2;
    check_both_paths(h, T, DiscretizationMethod::tustin, vec({w2 / d0, 2.0 * w2 / d0, w2 / d0}),
                     vec({1.0, (2.0 * w2 - 2.0 * c * c) / d0, (c * c - bw * c + w2) / d0}));
  }
  // Forward Euler, times T^2: z^2 + (bw T - 2) z + (1 - bw T + wn^2 T^2), num wn^2 T^2.
  check_both_paths(h, T, DiscretizationMethod::forward_euler, vec({w2 * T * T}),
                   vec({1.0, bw * T - 2.0, 1.0 - bw * T + w2 * T * T}));
  // Backward Euler, times T^2 z^2: (1 + bw T + wn^2 T^2) z^2 - (2 + bw T) z + 1, num wn^2 T^2 z^2.
  {
    const double d0 = 1.0 + bw * T + w2 * T * T;
    check_both_paths(h, T, DiscretizationMethod::backward_euler, vec({w2 * T * T / d0, 0.0, 0.0}),
                     vec({1.0, -(2.0 + bw * T) / d0, 1.0 / d0}));
  }
  // Matched: poles exp(p T) = r e^(+-j wd T) with r = e^(-zeta wn T); one of the two zeros at
  // infinity goes to z = -1; DC gain 1: k (1 + 1) / (1 - 2 r cos(wd T) + r^2) = 1.
  {
    const double r = std::exp(-zeta * wn * T);
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    const double den1 = -2.0 * r * std::cos(wd * T);
    const double kd = (1.0 + den1 + r * r) / 2.0;
    check_both_paths(h, T, DiscretizationMethod::matched, vec({kd, kd}), vec({1.0, den1, r * r}));
  }
}

TEST_CASE("c2d of 1/(s(s+a)): zoh and matched with a pole at the origin", "[lti][c2d]") {
  const double a = 5.0;
  const double T = 0.1;
  const double e = std::exp(-a * T);
  const TransferFunction h = tf({1.0}, {1.0, a, 0.0});
  // ZOH: ((z-1)/z) Z{1/(s^2 (s+a))} = ((aT - 1 + e) z + (1 - e - aT e)) / (a^2 (z-1)(z-e)).
  check_both_paths(h, T, DiscretizationMethod::zoh,
                   vec({(a * T - 1.0 + e) / (a * a), (1.0 - e - a * T * e) / (a * a)}),
                   vec({1.0, -(1.0 + e), e}));
  // Matched (Octave rule): poles 1 and e, one zero at -1; the pole at s = 0 moves the gain
  // match to s = w = 0.1/T, z = q = e^0.1: k (q+1)/((q-1)(q-e)) = 1/(w (w + a)).
  const double w = 0.1 / T;
  const double q = std::exp(0.1);
  const double kd = (q - 1.0) * (q - e) / ((q + 1.0) * w * (w + a));
  const TransferFunction m = cosim::c2d(h, T, DiscretizationMethod::matched);
  CHECK(coefficient_error(m.num, vec({kd, kd})) < kClosedForm);
  CHECK(coefficient_error(m.den, vec({1.0, -(1.0 + e), e})) < kClosedForm);
}
