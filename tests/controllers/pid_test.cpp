// The discrete PID against difference equations worked by hand: each part by the
// substitution formula of its method, and the clamping rule of pid_controller.hpp tick by
// tick. Gains and periods are small binary fractions where possible, so most products
// are exact; the 1e-12 margin absorbs the rounding of c2d's polynomial arithmetic.
#include "cosim/controllers/pid_controller.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>
#include "tests/controllers/controller_test_support.hpp"

#include "cosim/core/error.hpp"

using namespace cosim;

namespace {

PidParameters pid(double Kp, double Ki, double Kd, double Tf_s, double period_s,
                  DiscretizationMethod method) {
  PidParameters p;
  p.Kp = Kp;
  p.Ki = Ki;
  p.Kd = Kd;
  p.Tf_s = Tf_s;
  p.period_s = period_s;
  p.method = method;
  return p;
}

using test::check_equal;
using test::respond;

const std::vector<double> kErrors = {1.0, 2.0, 0.0, -1.0, 3.0};

}  // namespace

TEST_CASE("backward Euler PI is u(k) = u(k-1) + (Kp + Ki T) e(k) - Kp e(k-1)", "[pid]") {
  // Kp = 2, Ki = 0.5, T = 0.5: u(k) = u(k-1) + 2.25 e(k) - 2 e(k-1).
  PidController c(pid(2.0, 0.5, 0.0, 0.0, 0.5, DiscretizationMethod::backward_euler));
  // u0 = 2.25; u1 = 2.25 + 4.5 - 2 = 4.75; u2 = 4.75 - 4 = 0.75; u3 = 0.75 - 2.25 = -1.5;
  // u4 = -1.5 + 6.75 + 2 = 7.25
  check_equal(respond(c, kErrors), {2.25, 4.75, 0.75, -1.5, 7.25});
  // C(z) = ((Kp + Ki T) z - Kp)/(z - 1)
  const TransferFunction cz = c.transfer_function();
  REQUIRE(cz.num.size() == 2);
  REQUIRE(cz.den.size() == 2);
  CHECK(cz.num[0] == Approx(2.25).margin(1e-12));
  CHECK(cz.num[1] == Approx(-2.0).margin(1e-12));
  CHECK(cz.den[1] == Approx(-1.0).margin(1e-12));
  CHECK(cz.period_s == 0.5);
}

TEST_CASE("Tustin integral is I(k) = I(k-1) + Ki T/2 (e(k) + e(k-1))", "[pid]") {
  // Ki = 1, T = 0.5: I(k) = I(k-1) + 0.25 (e(k) + e(k-1)), e(-1) = 0.
  PidController c(pid(0.0, 1.0, 0.0, 0.0, 0.5, DiscretizationMethod::tustin));
  // I0 = 0.25; I1 = 0.25 + 0.75 = 1; I2 = 1 + 0.5 = 1.5; I3 = 1.5 - 0.25 = 1.25;
  // I4 = 1.25 + 0.5 = 1.75
  check_equal(respond(c, kErrors), {0.25, 1.0, 1.5, 1.25, 1.75});
  CHECK(c.integral() == Approx(1.75).margin(1e-12));
}

TEST_CASE("ZOH integral is I(k) = I(k-1) + Ki T e(k-1)", "[pid]") {
  // Ki/s has the step response Ki t: sampled, Ki T/(z - 1). Ki = 2, T = 0.25.
  PidController c(pid(0.0, 2.0, 0.0, 0.0, 0.25, DiscretizationMethod::zoh));
  // I0 = 0; I1 = 0.5; I2 = 0.5 + 1 = 1.5; I3 = 1.5; I4 = 1.5 - 0.5 = 1
  check_equal(respond(c, kErrors), {0.0, 0.5, 1.5, 1.5, 1.0});
}

TEST_CASE("backward Euler derivative is D(k) = Tf/(Tf+T) D(k-1) + Kd/(Tf+T) (e(k) - e(k-1))",
          "[pid]") {
  // Kd = 3, Tf = 0.5, T = 0.25: D(k) = (2/3) D(k-1) + 4 (e(k) - e(k-1)).
  PidController c(pid(0.0, 0.0, 3.0, 0.5, 0.25, DiscretizationMethod::backward_euler));
  // D0 = 4; D1 = 8/3; D2 = 16/9 - 4 = -20/9; D3 = -40/27
  check_equal(respond(c, {1.0, 1.0, 0.0, 0.0}), {4.0, 8.0 / 3.0, -20.0 / 9.0, -40.0 / 27.0});
}

TEST_CASE("the three parts add: P + Tustin I + Tustin D", "[pid]") {
  // Tustin D: Kd s/(Tf s + 1) with s = (2/T)(z-1)/(z+1) is
  // D(k) = (2Tf - T)/(2Tf + T) D(k-1) + 2Kd/(2Tf + T) (e(k) - e(k-1)).
  // Kp = 1, Ki = 1, Kd = 1, Tf = 0.25, T = 0.5: D(k) = 0 * D(k-1) + 2 (e(k) - e(k-1)).
  PidController c(pid(1.0, 1.0, 1.0, 0.25, 0.5, DiscretizationMethod::tustin));
  // P: 1, 2, 0, -1, 3; I (as the Tustin test): 0.25, 1, 1.5, 1.25, 1.75;
  // D: 2, 2, -4, -2, 8
  check_equal(respond(c, kErrors), {3.25, 5.0, -2.5, -1.75, 12.75});
}

TEST_CASE("the PID acts on the error r - y", "[pid]") {
  PidController c(pid(4.0, 0.0, 0.0, 0.0, 0.1, DiscretizationMethod::tustin));
  const double y = 0.25;
  CHECK(c.update(1.0, {&y, 1}) == Approx(4.0 * 0.75).margin(1e-12));
}

TEST_CASE("clamping holds the integral while saturated; without it the output stays saturated",
          "[pid]") {
  // Backward Euler PI, Kp = 1, Ki = 1, T = 0.5 (integral step 0.5 e(k)), |u| <= 2.2.
  // e = 1.5 for ticks 0..9, then e = -1.
  PidParameters p = pid(1.0, 1.0, 0.0, 0.0, 0.5, DiscretizationMethod::backward_euler);
  p.u_min = -2.2;
  p.u_max = 2.2;
  std::vector<double> errors(10, 1.5);
  errors.resize(14, -1.0);

  // By the rule, with v = P + I(k-1):
  // k0: v = 1.5 < 2.2, so I0 = 0.75 and u0 = clamp(2.25) = 2.2 (saturated);
  // k1..9: v = 1.5 + 0.75 = 2.25 >= 2.2 and the step +0.75 drives further: I holds 0.75,
  //   u = 2.2;
  // k10: e = -1, v = -0.25 inside: I10 = 0.25, u10 = -0.75; k11: I = -0.25, u = -1.25;
  // k12: I = -0.75, u = -1.75; k13: v = -1.75, I = -1.25, u = -2.25 -> -2.2.
  PidController c(p);
  std::vector<double> u, integral;
  for (const double e : errors) {
    const double y = 0.0;
    u.push_back(c.update(e, {&y, 1}));
    integral.push_back(c.integral());
  }
  std::vector<double> expected_u(10, 2.2);
  expected_u.insert(expected_u.end(), {-0.75, -1.25, -1.75, -2.2});
  check_equal(u, expected_u);
  std::vector<double> expected_integral(10, 0.75);
  expected_integral.insert(expected_integral.end(), {0.25, -0.25, -0.75, -1.25});
  check_equal(integral, expected_integral);

  // Without anti-windup I(k) = 0.75 (k + 1) up to I9 = 7.5; after the reversal
  // I(10 + j) = 7.5 - 0.5 (j + 1) and v = -1 + I = 6 - 0.5 j > 2.2 for j <= 7: eight more
  // saturated ticks, where clamping recovers on the first (u10 = -0.75 above).
  constexpr int kWindupRecoveryTicks = 8;
  double windup_integral = 0.0;
  int saturated_after_reversal = 0;
  for (int k = 0; k < 30; ++k) {
    const double e = k < 10 ? 1.5 : -1.0;
    windup_integral += 0.5 * e;
    if (k >= 10 && e + windup_integral > 2.2) ++saturated_after_reversal;
  }
  CHECK(saturated_after_reversal == kWindupRecoveryTicks);
}

TEST_CASE("clamping at the lower limit mirrors the upper one", "[pid]") {
  PidParameters p = pid(1.0, 1.0, 0.0, 0.0, 0.5, DiscretizationMethod::backward_euler);
  p.u_min = -2.2;
  p.u_max = 2.2;
  PidController c(p);
  // As above with the signs flipped: I0 = -0.75 then held; after the reversal -0.25.
  check_equal(respond(c, {-1.5, -1.5, -1.5, 1.0}), {-2.2, -2.2, -2.2, 0.75});
  CHECK(c.integral() == Approx(-0.25).margin(1e-12));
}

TEST_CASE("one-sided PID output limits", "[pid]") {
  PidParameters p = pid(2.0, 0.0, 0.0, 0.0, 0.1, DiscretizationMethod::tustin);
  p.u_max = 1.0;
  PidController c(p);
  check_equal(respond(c, {1.0, -10.0}), {1.0, -20.0});
}

TEST_CASE("describe reports gains, method, the parts' coefficients and the limits", "[pid]") {
  PidParameters p = pid(1.0, 1.0, 3.0, 0.5, 0.25, DiscretizationMethod::backward_euler);
  p.u_min = -5.0;
  p.u_max = 5.0;
  const nlohmann::json d = PidController(p).describe();
  CHECK(d.at("type") == "pid");
  CHECK(d.at("method") == "backward_euler");
  CHECK(d.at("Kd").get<double>() == 3.0);
  CHECK(d.at("Tf").get<double>() == 0.5);
  CHECK(d.at("u_min").get<double>() == -5.0);
  CHECK(d.at("u_max").get<double>() == 5.0);
  // I(z) = Ki T z/(z - 1) = 0.25 z/(z - 1); D(z) = 4 (z - 1)/(z - 2/3)
  CHECK(d.at("integral").at("num")[0].get<double>() == Approx(0.25).margin(1e-12));
  CHECK(d.at("integral").at("num")[1].get<double>() == Approx(0.0).margin(1e-12));
  CHECK(d.at("integral").at("den")[1].get<double>() == Approx(-1.0).margin(1e-12));
  CHECK(d.at("derivative").at("num")[0].get<double>() == Approx(4.0).margin(1e-12));
  CHECK(d.at("derivative").at("num")[1].get<double>() == Approx(-4.0).margin(1e-12));
  CHECK(d.at("derivative").at("den")[1].get<double>() == Approx(-2.0 / 3.0).margin(1e-12));
  CHECK(PidController(pid(1.0, 0.0, 0.0, 0.0, 0.1, DiscretizationMethod::tustin))
            .describe()
            .at("derivative")
            .is_null());
}

TEST_CASE("impulse invariance discretizes a PI but refuses the derivative part", "[pid]") {
  // Ki/s has h(t) = Ki: h_d[k] = T Ki for k >= 0, I(z) = T Ki z/(z - 1).
  PidController c(pid(0.0, 2.0, 0.0, 0.0, 0.25, DiscretizationMethod::impulse));
  check_equal(respond(c, {1.0, 1.0}), {0.5, 1.0});
  CHECK_THROWS_WITH(PidController(pid(1.0, 0.0, 1.0, 0.1, 0.1, DiscretizationMethod::impulse)),
                    Catch::Contains("impulse invariance cannot discretize the derivative part"));
}

TEST_CASE("bad PID parameters are InputErrors", "[pid]") {
  const auto tustin = DiscretizationMethod::tustin;
  CHECK_THROWS_WITH(PidController(pid(1.0, 0.0, 1.0, 0.0, 0.1, tustin)), Catch::Contains("Tf > 0"));
  CHECK_THROWS_WITH(PidController(pid(1.0, 0.0, 1.0, -0.1, 0.1, tustin)),
                    Catch::Contains("Tf > 0"));
  CHECK_NOTHROW(PidController(pid(1.0, 1.0, 0.0, 0.0, 0.1, tustin)));
  CHECK_THROWS_WITH(PidController(pid(std::nan(""), 0.0, 0.0, 0.0, 0.1, tustin)),
                    Catch::Contains("Kp must be finite"));
  CHECK_THROWS_WITH(
      PidController(pid(1.0, std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.1, tustin)),
      Catch::Contains("Ki must be finite"));
  CHECK_THROWS_AS(PidController(pid(1.0, 0.0, 0.0, 0.0, 0.0, tustin)), InputError);
  PidParameters p = pid(1.0, 0.0, 0.0, 0.0, 0.1, tustin);
  p.u_min = 1.0;
  p.u_max = 1.0;
  CHECK_THROWS_WITH(PidController(p), Catch::Contains("u_min < u_max"));
}
