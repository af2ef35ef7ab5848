// scenarios/generic/two_zone_temperature.yaml: two controllers driving two plant inputs,
// each on its own set-point, at two rates. Every log point (each 0.5 s tick) against the
// lifted discrete model written here: the two zones by Eigen's expm of [[A, B], [0, 0]]
// over 0.5 s, the two Tustin PI laws as difference equations, heater 2 every other tick
// (it runs first at a common tick: it is listed first). The lifted poles of both loops
// against the monodromy of that recursion, and heater2's loop gain (heater1's closed)
// against the same recursion broken at q2. And the wiring errors of several plant inputs
// and set-points.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "cosim/analysis/cascade_loop_gains.hpp"
#include "cosim/analysis/final_value.hpp"
#include "cosim/analysis/loop_analysis.hpp"
#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/analysis/operating_point.hpp"
#include "cosim/analysis/stability.hpp"
#include "cosim/core/error.hpp"
#include "tests/scenarios/broken_loop.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/scenarios/return_difference_check.hpp"
#include "tests/scenarios/trace_column.hpp"
#include "tests/scenarios/tustin_pi.hpp"
#include "tests/scenarios/two_zones.hpp"

using namespace cosim;
using test::column;
using test::TustinPi;

namespace {

const std::string kZones = COSIM_SOURCE_DIR "/scenarios/generic/two_zone_temperature.yaml";
constexpr double h = 0.5;          // s, heater 1's period; heater 2's is 2 h
constexpr double kStep2_s = 60.0;  // zone 2's set-point steps from 0 to 3 K here

}  // namespace

TEST_CASE("two heaters on two set-points follow the lifted discrete model of both loops",
          "[scenarios][mimo]") {
  const test::FinishedRun r = test::run_to_end(kZones);
  const MemoryLog& log = r.trace;
  const Eigen::Matrix2d Ad = test::zones_over(h).Ad, Bd = test::zones_over(h).Bd;

  TustinPi heater1(3.0, 0.45, h), heater2(6.0, 0.45, 2.0 * h);
  Eigen::Vector2d x = Eigen::Vector2d::Zero(), q = Eigen::Vector2d::Zero();
  const std::span<const double> T1 = column(log, "rooms.T1"), T2 = column(log, "rooms.T2");
  const std::span<const double> q1 = column(log, "u.heater1"), q2 = column(log, "u.heater2");
  const std::span<const double> r2 = column(log, "r.zone2");
  REQUIRE(log.t_s.size() == 241);  // a row at every heater 1 tick
  for (std::size_t n = 0; n < log.t_s.size(); ++n) {
    const double t = static_cast<double>(n) * h;
    INFO("t = " << t << " s");
    const double zone2_setpoint = t >= kStep2_s ? 3.0 : 0.0;
    if (n % 2 == 0) q(1) = heater2.update(zone2_setpoint - x(1));
    q(0) = heater1.update(5.0 - x(0));
    CHECK(log.t_s[n] == Approx(t).margin(1e-12));
    CHECK(T1[n] == Approx(x(0)).margin(1e-9));
    CHECK(T2[n] == Approx(x(1)).margin(1e-9));
    CHECK(q1[n] == Approx(q(0)).margin(1e-9));
    CHECK(q2[n] == Approx(q(1)).margin(1e-9));
    CHECK(r2[n] == zone2_setpoint);
    CHECK(log.r[n] == 5.0);
    x = Ad * x + Bd * q;
  }
  // Both zones settle on their set-points.
  CHECK(x(0) == Approx(5.0).margin(1e-3));
  CHECK(x(1) == Approx(3.0).margin(1e-3));
}

TEST_CASE("both loops lifted over 1 s have the poles of the test's own recursion",
          "[scenarios][mimo]") {
  // The autonomous loop (set-points 0) over one common period, as the recursion above
  // runs it: state [T1, T2, heater1's u and e, heater2's u and e]; the holds are the u.
  const Eigen::Matrix2d Ad = test::zones_over(h).Ad, Bd = test::zones_over(h).Bd;
  const auto period = [&](const Eigen::VectorXd& s) {
    Eigen::Vector2d x = s.head<2>();
    TustinPi heater1(3.0, 0.45, h), heater2(6.0, 0.45, 2.0 * h);
    heater1.u = s(2), heater1.e = s(3), heater2.u = s(4), heater2.e = s(5);
    for (int n = 0; n < 2; ++n) {
      if (n == 0) heater2.update(-x(1));
      heater1.update(-x(0));
      x = Ad * x + Bd * Eigen::Vector2d(heater1.u, heater2.u);
    }
    Eigen::VectorXd next(6);
    next << x, heater1.u, heater1.e, heater2.u, heater2.e;
    return next;
  };
  Eigen::MatrixXd monodromy(6, 6);
  for (Eigen::Index i = 0; i < 6; ++i) monodromy.col(i) = period(Eigen::VectorXd::Unit(6, i));
  const ScenarioRun run(load_scenario(kZones));
  const MultirateLoopPoles lifted = multirate_loop_poles(run.linear_loop());
  REQUIRE(lifted.refusal.empty());
  REQUIRE(lifted.poles.has_value());
  CHECK(lifted.poles->period_s == 2.0 * h);
  test::check_poles_of_monodromy(lifted.poles->poles, monodromy);
  const test::FinishedRun r = test::run_to_end(kZones);
  CHECK_THAT(run_stability(*r.run).verdict(), Catch::StartsWith("closed loop stable"));
}

TEST_CASE("heater2's loop broken at its command, heater1's closed, has the test recursion's gain",
          "[scenarios][mimo]") {
  // Over heater2's period (two heater 1 ticks), from q2 held to T2 at heater2's next
  // tick: s' = F s + G q2 on s = [T1, T2, heater1's u and e], y = T2.
  const Eigen::Matrix2d Ad = test::zones_over(h).Ad, Bd = test::zones_over(h).Bd;
  // On [T1, T2, heater1's u and e, q2], q2 held.
  const auto period = [&](const Eigen::VectorXd& s) {
    Eigen::Vector2d x = s.head<2>();
    TustinPi heater1(3.0, 0.45, h);
    heater1.u = s(2), heater1.e = s(3);
    for (int n = 0; n < 2; ++n) {
      heater1.update(-x(0));
      x = Ad * x + Bd * Eigen::Vector2d(heater1.u, s(4));
    }
    Eigen::VectorXd next(5);
    next << x, heater1.u, heater1.e, s(4);
    return next;
  };
  const test::BrokenLoop P = test::broken_loop(period, 5, {0, 1, 2, 3}, 4);
  const TustinPi heater2(6.0, 0.45, 2.0 * h);

  const ScenarioRun run(load_scenario(kZones));
  const std::vector<CascadeLoopGain> loops = cascade_loop_gains(run.linear_loop());
  REQUIRE(loops.size() == 2);
  REQUIRE(loops[0].gain.has_value());
  CHECK(loops[0].period_s == 2.0 * h);
  CHECK(loops[0].gain->form == "C(z) P_inner(z)");
  test::check_loop_gain(loops[0].gain->L, P, Eigen::RowVectorXd::Unit(4, 1),
                        [&](std::complex<double> z) { return heater2.at(z); }, 2.0 * h,
                        {0.05, 0.3, 1.0, 3.0});  // rad/s, up to pi / T
  // The spec on heater2's loop reads that gain, in the analysis as in the run.
  const std::vector<FrequencySpecResult> specs = analyze_loop(run).specs;
  REQUIRE(specs.size() == 1);
  const test::FinishedRun finished = test::run_to_end(kZones);
  const auto in_run = std::find_if(
      finished.verdicts.begin(), finished.verdicts.end(),
      [&](const SpecVerdict& v) { return metric_label(v.spec) == metric_label(specs[0].spec); });
  REQUIRE(in_run != finished.verdicts.end());
  CHECK(specs[0].value.value == Approx(in_run->value).epsilon(1e-12));
  CHECK(specs[0].pass);
  // heater1's loop would have heater2's close around it every other period.
  CHECK_FALSE(loops[1].gain.has_value());
  CHECK(loops[1].refusal ==
        "the period of the controller 'heater2' (1 s) does not divide that of the controller "
        "'heater1' (0.5 s): the loops closed beside it would not repeat over each of its "
        "periods; its return difference over 1 s, broken at each of its ticks, follows");
}

TEST_CASE("heater1's loop, repeating over heater2's period only, broken at both its ticks",
          "[scenarios][mimo]") {
  // Over 1 s from just before a common tick: heater2 ticks at 0, heater1 at 0 and 0.5 s,
  // its PI updating from T1 while q1 is the channel of that tick (u0, then u1) and what it
  // feeds back is -its output. On s = [T1, T2, heater1's u and e, heater2's u and e]:
  // s' = F s + G u, y = Y s + D u, D carrying u0 to the feedback at 0.5 s.
  const Eigen::Matrix2d Ad = test::zones_over(h).Ad, Bd = test::zones_over(h).Bd;
  const auto span = [&](const Eigen::VectorXd& s, const Eigen::Vector2d& u) {
    Eigen::Vector2d x = s.head<2>(), y;
    TustinPi heater1(3.0, 0.45, h), heater2(6.0, 0.45, 2.0 * h);
    heater1.u = s(2), heater1.e = s(3), heater2.u = s(4), heater2.e = s(5);
    for (int n = 0; n < 2; ++n) {
      if (n == 0) heater2.update(-x(1));
      y(n) = -heater1.update(-x(0));
      x = Ad * x + Bd * Eigen::Vector2d(u(n), heater2.u);
    }
    Eigen::VectorXd next(8);
    next << x, heater1.u, heater1.e, heater2.u, heater2.e, y;
    return next;
  };
  Eigen::MatrixXd F(6, 6), G(6, 2), Y(2, 6), D(2, 2);
  for (Eigen::Index i = 0; i < 6; ++i) {
    const Eigen::VectorXd next = span(Eigen::VectorXd::Unit(6, i), Eigen::Vector2d::Zero());
    F.col(i) = next.head<6>();
    Y.col(i) = next.tail<2>();
  }
  for (Eigen::Index i = 0; i < 2; ++i) {
    const Eigen::VectorXd next = span(Eigen::VectorXd::Zero(6), Eigen::Vector2d::Unit(i));
    G.col(i) = next.head<6>();
    D.col(i) = next.tail<2>();
  }
  CHECK(D(0, 0) == 0.0);
  CHECK(D(0, 1) == 0.0);
  CHECK(D(1, 0) != 0.0);

  const ScenarioRun run(load_scenario(kZones));
  const std::vector<ReturnDifference> d = return_differences(run.linear_loop());
  REQUIRE(d.size() == 1);
  CHECK(d[0].name == "heater1");
  CHECK(d[0].ticks == 2);
  test::check_least_singular_value(d[0], {F, G, Y, 2.0 * h, D});

  // A spec on it, in the run and in the analysis alike.
  const test::FinishedRun r = test::run_to_end(
      kZones, {"specs=[{metric: return_difference_min, loop: heater1, min: 0.1}]"});
  REQUIRE(r.verdicts.size() == 1);
  CHECK(r.verdicts[0].value == *d[0].least_singular_value);
  const std::vector<FrequencySpecResult> specs = analyze_loop(*r.run).specs;
  REQUIRE(specs.size() == 1);
  CHECK(specs[0].value.value == *d[0].least_singular_value);
  CHECK(specs[0].pass == r.verdicts[0].pass);
}

TEST_CASE("the equilibrium holds each zone at its own set-point's final value, by its heater",
          "[scenarios][mimo]") {
  // A x + B q = 0 at x = (5, 3) K: q = -B^-1 A x.
  const Eigen::Vector2d x(5.0, 3.0);
  const Eigen::Vector2d q = -test::zones_B().inverse() * test::zones_A() * x;
  const ScenarioRun run(load_scenario(kZones));
  const OperatingPoint op = operating_point(run);
  test::check_rest(op, x, q);
  CHECK(op.inputs[1].source == "holds rooms.T2 at the set-point zone2's final value");
}

TEST_CASE("two proportional heaters at two rates rest where the loop's equations say",
          "[scenarios][mimo]") {
  // With Ki = 0: q1 = 3 (5 - T1), q2 = 6 (3 - T2), and A T + B q = 0, whatever the rates.
  const Eigen::Matrix2d A = test::zones_A(), B = test::zones_B();
  const Eigen::Matrix2d Kp = Eigen::Vector2d(3.0, 6.0).asDiagonal();
  const Eigen::Vector2d r(5.0, 3.0);
  const Eigen::Vector2d x = (A - B * Kp).partialPivLu().solve(-B * Kp * r);
  const test::FinishedRun p_only = test::run_to_end(
      kZones, {"controllers.0.Ki=0.0", "controllers.1.Ki=0.0", "duration=240.0", "specs=[]"});
  const FinalValue end = final_value(*p_only.run, run_stability(*p_only.run));
  INFO(end.reason);
  CHECK(end.exact);
  CHECK(end.value == Approx(x(0)).epsilon(1e-12));
  CHECK(std::abs(x(0) - 5.0) > 0.5);  // no integral action: short of the set-point
  // The run goes there: zone 1 at the end of 240 s (the slowest pole 0.86 per second).
  CHECK(p_only.trace.y.back() == Approx(x(0)).margin(1e-6));
  // With the PIs, both zones end on their set-points, as the integrators demand.
  const test::FinishedRun pi = test::run_to_end(kZones);
  const FinalValue pi_end = final_value(*pi.run, run_stability(*pi.run));
  CHECK(pi_end.exact);
  CHECK(pi_end.value == Approx(5.0).epsilon(1e-12));
  // heater2's limits: the rest needs q2 = 2 kW (the equilibrium below). Inside 10 kW, and
  // saturating only at zone 2's step (60 s, before the last quarter), the end is the rest;
  // stepped at 100 s, heater2 still saturates in the last quarter; below 2 kW there is no
  // rest inside its limits.
  const auto end_with = [](const std::vector<std::string>& overrides) {
    const test::FinishedRun limited = test::run_to_end(kZones, overrides);
    return final_value(*limited.run, run_stability(*limited.run));
  };
  const FinalValue inside = end_with({"controllers.0.u_max=10.0"});
  INFO(inside.reason);
  CHECK(inside.exact);
  CHECK(end_with({"controllers.0.u_max=10.0", "setpoints.zone2.time=100.0"}).reason ==
        "the loop is not linear over the last quarter of the run (the controller's output "
        "limits)");
  CHECK(end_with({"controllers.0.u_max=1.0"}).reason ==
        "the linear loop's steady state is outside the controller's limits");
}

TEST_CASE("several plant inputs' and set-points' wiring errors name the file, line and key",
          "[scenarios][mimo]") {
  const auto fails = [](const std::vector<std::string>& overrides) {
    return test::run_to_end(kZones, overrides);
  };
  CHECK_THROWS_WITH(fails({"controllers.0.command=q1"}),
                    Catch::Contains("two_zone_temperature.yaml") &&
                        Catch::Contains("controllers.1.command: the plant input 'q1' is driven by "
                                        "controllers.0 ('heater2') already"));
  CHECK_THROWS_WITH(fails({"controllers.0.reference=zone3"}),
                    Catch::Contains("controllers.0.reference: 'zone3' is not a set-point") &&
                        Catch::Contains("known: setpoint, zone2)"));
  CHECK_THROWS_WITH(fails({"controllers.0.name=zone2"}),
                    Catch::Contains("controllers.0.name: 'zone2' names a set-point"));
  CHECK_THROWS_WITH(fails({"setpoints={setpoint: 1.0}"}),
                    Catch::Contains("setpoints.setpoint") &&
                        Catch::Contains("'setpoint' names the scenario's set-point"));
  CHECK_THROWS_WITH(fails({"setpoints={}"}),
                    Catch::Contains("setpoints: expected a mapping of named set-points"));
  CHECK_THROWS_WITH(
      fails({"controllers=[{name: heater1, type: pid, period: 0.5, Kp: 3.0, reference: zone2}]"}),
      Catch::Contains("setpoints: named set-points are the references of several controllers"));
  const Scenario unread = load_scenario(kZones, {"controllers.0.reference=setpoint"});
  REQUIRE(unread.warnings.size() == 1);
  CHECK_THAT(unread.warnings[0],
             Catch::Contains("setpoints.zone2: no controller's reference names it"));
}
