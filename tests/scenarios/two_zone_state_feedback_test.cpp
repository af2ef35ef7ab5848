// scenarios/generic/two_zone_state_feedback.yaml: one state feedback driving both heaters
// of the two zones. Every tick against the recursion written here on the zones' exact
// discretization by Eigen's expm over 0.5 s, q = -K T + kr r written to both holds; the
// lifted poles against that recursion's; the equilibrium and the final value against the
// law at rest; a state feedback at 1 s beside a PI at 0.5 s (two_zone_temperature.yaml's
// heater2 replaced), its trace, lifted poles and loop gain against the recursion of both;
// and the errors of a controller with several commands, at their file, line and key.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "cosim/analysis/cascade_loop_gains.hpp"
#include "cosim/analysis/final_value.hpp"
#include "cosim/analysis/loop_analysis.hpp"
#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/analysis/operating_point.hpp"
#include "cosim/analysis/stability.hpp"
#include "cosim/core/error.hpp"
#include "cosim/lti/stability_margins.hpp"
#include "tests/scenarios/broken_loop.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/scenarios/return_difference_check.hpp"
#include "tests/scenarios/trace_column.hpp"
#include "tests/scenarios/tustin_pi.hpp"
#include "tests/scenarios/two_zones.hpp"

using namespace cosim;
using test::column;

namespace {

const std::string kFile = COSIM_SOURCE_DIR "/scenarios/generic/two_zone_state_feedback.yaml";
const std::string kZones = COSIM_SOURCE_DIR "/scenarios/generic/two_zone_temperature.yaml";
constexpr double T = 0.5, kSetpoint = 5.0;  // s, K

}  // namespace

TEST_CASE("one state feedback drives both heaters as the exact recursion does",
          "[scenarios][mimo]") {
  const test::FinishedRun r = test::run_to_end(kFile);
  const auto [Ad, Bd] = test::zones_over(T);
  Eigen::Matrix2d K;
  K << 3.5, 0.5, 0.5, 8.5;
  const Eigen::Vector2d kr(5.0, 10.0);

  const MemoryLog& log = r.trace;
  const std::span<const double> T1 = column(log, "rooms.T1"), T2 = column(log, "rooms.T2");
  const std::span<const double> q1 = column(log, "u.q1"), q2 = column(log, "u.q2");
  REQUIRE(log.t_s.size() == 61);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < log.t_s.size(); ++k) {
    INFO("t = " << log.t_s[k] << " s");
    const Eigen::Vector2d q = -K * x + kr * kSetpoint;
    CHECK(T1[k] == Approx(x(0)).margin(1e-9));
    CHECK(T2[k] == Approx(x(1)).margin(1e-9));
    CHECK(q1[k] == Approx(q(0)).margin(1e-9));
    CHECK(q2[k] == Approx(q(1)).margin(1e-9));
    CHECK(log.u[k] == Approx(q(0)).margin(1e-9));  // u: the first command's input
    x = Ad * x + Bd * q;
  }
  // Both zones at the set-point, as kr was chosen for.
  CHECK(x(0) == Approx(kSetpoint).margin(1e-4));
  CHECK(x(1) == Approx(kSetpoint).margin(1e-4));
  for (const SpecVerdict& v : r.verdicts) {
    INFO(v.spec.metric << " = " << v.value);
    CHECK(v.pass);
  }
}

TEST_CASE("the loop over both heaters lifted has the poles of Ad - Bd K", "[scenarios][mimo]") {
  // One tick moves [T1, T2] by Ad T + Bd q with q = -K T (r = 0): the sampled closed loop.
  const auto [Ad, Bd] = test::zones_over(T);
  Eigen::Matrix2d K;
  K << 3.5, 0.5, 0.5, 8.5;
  const ScenarioRun run(load_scenario(kFile));
  const MultirateLoopPoles lifted = multirate_loop_poles(run.linear_loop());
  REQUIRE(lifted.refusal.empty());
  REQUIRE(lifted.poles.has_value());
  CHECK(lifted.poles->period_s == T);
  test::check_poles_of_monodromy(lifted.poles->poles, Ad - Bd * K);
  const test::FinishedRun r = test::run_to_end(kFile);
  CHECK_THAT(run_stability(*r.run).verdict(), Catch::StartsWith("closed loop stable"));
}

TEST_CASE("each heater's loop broken at its command, the other closed, has the closed form's gain",
          "[scenarios][mimo]") {
  // Broken at q_i, the other command q_j = -K_j T closed at each tick: T' = (Ad - Bd_j K_j) T +
  // Bd_i q_i, and the law feeds back K_i T: L_i(z) = K_i (zI - Ad + Bd_j K_j)^-1 Bd_i.
  const auto [Ad, Bd] = test::zones_over(T);
  Eigen::Matrix2d K;
  K << 3.5, 0.5, 0.5, 8.5;
  const ScenarioRun run(load_scenario(kFile));
  const std::vector<CascadeLoopGain> loops = cascade_loop_gains(run.linear_loop());
  REQUIRE(loops.size() == 2);
  for (Eigen::Index i = 0; i < 2; ++i) {
    const Eigen::Index j = 1 - i;
    const CascadeLoopGain& loop = loops[static_cast<std::size_t>(i)];
    INFO("broken at q" << i + 1);
    CHECK(loop.command == (i == 0 ? "q1" : "q2"));
    REQUIRE(loop.gain.has_value());
    CHECK(loop.gain->form == "K P_inner(z)");
    const test::BrokenLoop P{Ad - Bd.col(j) * K.row(j), Bd.col(i)};
    test::check_loop_gain(loop.gain->L, P, K.row(i), [](std::complex<double>) { return 1.0; }, T,
                          {0.05, 0.3, 1.0, 3.0, 6.0});  // rad/s, up to pi / T
  }
  // A spec on the controller's loop has no one gain to read: each command has its own. (In
  // a list, under an outer loop on zone 2's set-point, as named set-points need two.)
  const test::FinishedRun r = test::run_to_end(
      kZones, {"controllers=[{name: outer, type: pid, period: 1.0, Kp: 1.0, discretize: tustin, "
               "reference: zone2, feedback: rooms.T2}, {name: both, type: state_feedback, "
               "period: 0.5, reference: outer, commands: [q1, q2], states: [rooms.T1, "
               "rooms.T2], K: [[3.5, 0.5], [0.5, 8.5]], kr: [5.0, 10.0]}]",
               "specs=[{metric: phase_margin_min, min: 30, loop: both}]"});
  REQUIRE(r.verdicts.size() == 1);
  CHECK_FALSE(r.verdicts[0].pass);
  const LoopAnalysis a = analyze_loop(*r.run);
  REQUIRE(a.specs.size() == 1);
  CHECK(a.specs[0].value.note ==
        "the controller gives several commands: a gain per command, broken one at a time; name "
        "the one the spec reads with command");
}

TEST_CASE("a frequency-domain spec names the command whose loop it reads, the other closed",
          "[scenarios][mimo]") {
  // q1's loop (its L checked against the closed form above) has a phase margin of 110.8 deg,
  // q2's 94.1: a bound of 100 passes at q1 and fails at q2, in the run and in analyze.
  const ScenarioRun run(load_scenario(kFile));
  const std::vector<CascadeLoopGain> loops = cascade_loop_gains(run.linear_loop());
  REQUIRE(loops.size() == 2);
  const double pm_q1 = *stability_margins(loops[0].gain->L).phase_margin_deg;
  const double pm_q2 = *stability_margins(loops[1].gain->L).phase_margin_deg;
  CHECK(pm_q1 == Approx(110.8).margin(0.05));
  CHECK(pm_q2 == Approx(94.1).margin(0.05));
  const test::FinishedRun r =
      test::run_to_end(kFile, {"specs=[{metric: phase_margin_min, command: q1, min: 100}, "
                               "{metric: phase_margin_min, command: q2, min: 100}]"});
  REQUIRE(r.verdicts.size() == 2);
  CHECK(metric_label(r.verdicts[1].spec) == "phase_margin_min(command=q2)");
  CHECK(r.verdicts[0].value == pm_q1);
  CHECK(r.verdicts[0].pass);
  CHECK(r.verdicts[1].value == pm_q2);
  CHECK_FALSE(r.verdicts[1].pass);
  const LoopAnalysis a = analyze_loop(*r.run);
  REQUIRE(a.specs.size() == 2);
  CHECK(a.specs[0].value.value == pm_q1);
  CHECK(a.specs[0].pass);
  CHECK(a.specs[1].value.value == pm_q2);
  CHECK_FALSE(a.specs[1].pass);

  // A command that is none of the controller's, one on a controller of one command, or on a
  // spec that is not read from a loop gain: each an input error at its key.
  const auto build = [](const std::string& file, const std::string& spec) {
    ScenarioRun(load_scenario(file, {"specs=[" + spec + "]"}));
  };
  CHECK_THROWS_WITH(build(kFile, "{metric: phase_margin_min, command: q3, min: 30}"),
                    Catch::Contains("specs.0.command: 'q3' is not a command of the controller "
                                    "(commands: q1, q2)"));
  CHECK_THROWS_WITH(build(kFile, "{metric: overshoot_pct, command: q1, max: 5}"),
                    Catch::Contains("specs.0.command: names the command at which a frequency-"
                                    "domain spec breaks its loop; overshoot_pct is read from the "
                                    "trace"));
  CHECK_THROWS_WITH(build(kFile, "{metric: return_difference_min, command: q1, min: 0.5}"),
                    Catch::Contains("breaks every command at once: give none"));
  CHECK_THROWS_WITH(
      build(kZones, "{metric: phase_margin_min, loop: heater2, command: q2, min: 30}"),
      Catch::Contains("specs.0.command: 'heater2' gives one command"));
}

TEST_CASE("both heaters broken at once: the return difference's least singular value and its spec",
          "[scenarios][mimo]") {
  // Broken at q1 and q2 together, L(z) = K (zI - Ad)^-1 Bd (2 x 2). The least singular value
  // of I + L(exp(j w T)) over (0, pi/T]: the reported one must be sigma at its frequency, and
  // a scan of 20000 frequencies finds none smaller; it bounds the simultaneous margins.
  const auto [Ad, Bd] = test::zones_over(T);
  Eigen::Matrix2d K;
  K << 3.5, 0.5, 0.5, 8.5;
  const ScenarioRun run(load_scenario(kFile));
  const std::vector<ReturnDifference> d = return_differences(run.linear_loop());
  REQUIRE(d.size() == 1);
  test::check_least_singular_value(d[0], {Ad, Bd, K, T});
  const double s = *d[0].least_singular_value;
  CHECK(d[0].gain_margin_low_db() == Approx(-20.0 * std::log10(1.0 + s)).epsilon(1e-12));
  CHECK(d[0].phase_margin_deg() ==
        Approx(2.0 * std::asin(s / 2.0) * 180.0 / std::numbers::pi).epsilon(1e-12));

  // A spec on it, in the run's verdicts and in analyze's specs alike.
  const test::FinishedRun r =
      test::run_to_end(kFile, {"specs=[{metric: return_difference_min, min: 0.8}, "
                               "{metric: return_difference_min, min: 0.95}]"});
  REQUIRE(r.verdicts.size() == 2);
  CHECK(r.verdicts[0].value == Approx(s).epsilon(1e-12));
  CHECK(r.verdicts[0].pass);
  CHECK_FALSE(r.verdicts[1].pass);
  const LoopAnalysis a = analyze_loop(*r.run);
  REQUIRE(a.specs.size() == 2);
  CHECK(a.specs[0].value.value == Approx(s).epsilon(1e-12));
  REQUIRE(a.specs[0].value.at_rad_s);
  CHECK(*a.specs[0].value.at_rad_s == d[0].at_rad_s);
  CHECK(a.specs[0].pass);
  CHECK_FALSE(a.specs[1].pass);
  // On a loop of one command there is none: it fails, saying so.
  const test::FinishedRun one = test::run_to_end(
      kZones, {"specs=[{metric: return_difference_min, min: 0.5, loop: heater2}]"});
  REQUIRE(one.verdicts.size() == 1);
  CHECK_FALSE(one.verdicts[0].pass);
  const LoopAnalysis b = analyze_loop(*one.run);
  REQUIRE(b.specs.size() == 1);
  CHECK_THAT(b.specs[0].value.note, Catch::Contains("no controller with several commands"));
}

TEST_CASE("with a computation delay both heaters are broken at their pending commands",
          "[scenarios][mimo]") {
  // The tick at t computes q into its pending commands, written to the holds at t + D: over
  // a period the zones move under the old commands q_old for D, then under the new q for
  // T - D. On s = [T; q_old] with q the input, s' = F s + G q with F = [[Ad(T-D) Ad(D),
  // Ad(T-D) Bd(D)], [0, 0]], G = [Bd(T-D); I], and K T fed back at the next tick:
  // L(z) = [K, 0] (zI - F)^-1 G. Each from the test's expm over D and T - D.
  constexpr double D = 0.1;  // s
  const auto [Ad_D, Bd_D] = test::zones_over(D);
  const auto [Ad_rest, Bd_rest] = test::zones_over(T - D);
  Eigen::Matrix2d K;
  K << 3.5, 0.5, 0.5, 8.5;
  Eigen::Matrix4d F = Eigen::Matrix4d::Zero();
  F.topLeftCorner<2, 2>() = Ad_rest * Ad_D;
  F.topRightCorner<2, 2>() = Ad_rest * Bd_D;
  Eigen::Matrix<double, 4, 2> G;
  G << Bd_rest, Eigen::Matrix2d::Identity();
  Eigen::Matrix<double, 2, 4> Y = Eigen::Matrix<double, 2, 4>::Zero();
  Y.leftCols<2>() = K;
  const ScenarioRun delayed(load_scenario(kFile, {"controller.delay=0.1"}));
  const std::vector<ReturnDifference> d = return_differences(delayed.linear_loop());
  REQUIRE(d.size() == 1);
  test::check_least_singular_value(d[0], {F, G, Y, T});
  const double s = *d[0].least_singular_value;
  // The delay costs margin: 0.88476, below the undelayed loop's.
  const ScenarioRun undelayed(load_scenario(kFile));
  CHECK(s < *return_differences(undelayed.linear_loop())[0].least_singular_value);
}

TEST_CASE("the equilibrium is the state feedback's law at rest on both heaters",
          "[scenarios][mimo]") {
  // A T + B q = 0 with q = -K T + kr r: T = -(A - B K)^-1 B kr r.
  const Eigen::Matrix2d A = test::zones_A(), B = test::zones_B();
  Eigen::Matrix2d K;
  K << 3.5, 0.5, 0.5, 8.5;
  const Eigen::Vector2d kr(5.0, 10.0);
  const Eigen::Vector2d x = -(A - B * K).partialPivLu().solve(B * kr * kSetpoint);
  const Eigen::Vector2d q = -K * x + kr * kSetpoint;
  const ScenarioRun run(load_scenario(kFile));
  const OperatingPoint op = operating_point(run);
  test::check_rest(op, x, q);
  CHECK_THAT(op.inputs[1].source, Catch::StartsWith("u = -K x + kr r"));
  // And a kr that leaves zone 2 short moves the rest with it, not onto the set-point.
  const ScenarioRun short_kr(load_scenario(kFile, {"controller.kr=[5.0, 5.0]"}));
  const Eigen::Vector2d kr_short(5.0, 5.0);
  const Eigen::Vector2d x_short = -(A - B * K).partialPivLu().solve(B * kr_short * kSetpoint);
  const OperatingPoint op_short = operating_point(short_kr);
  REQUIRE(op_short.state.has_value());
  CHECK((*op_short.state)(1) == Approx(x_short(1)).epsilon(1e-12));
  CHECK(std::abs(x_short(1) - kSetpoint) > 1.0);
  // The run's final value is that rest too: zone 1's.
  const test::FinishedRun r = test::run_to_end(kFile, {"controller.kr=[5.0, 5.0]", "specs=[]"});
  const FinalValue end = final_value(*r.run, run_stability(*r.run));
  INFO(end.reason);
  CHECK(end.exact);
  CHECK(end.value == Approx(x_short(0)).epsilon(1e-12));
  CHECK(r.trace.y.back() == Approx(x_short(0)).margin(1e-4));
}

TEST_CASE("a state feedback at 1 s beside a PI at 0.5 s follows, and lifts as, the recursion",
          "[scenarios][mimo]") {
  // two_zone_temperature.yaml with heater2 a state feedback q2 = -K2 T + kr2 r2 from both
  // zones, every 1 s; heater1 the Tustin PI on zone 1 every 0.5 s (heater2 first at a common
  // tick: it is listed first).
  const Eigen::RowVector2d K2(0.5, 8.5);
  constexpr double kr2 = 10.0, h = 0.5;
  const std::vector<std::string> heater2 = {
      "controllers.0={name: heater2, type: state_feedback, period: 1.0, reference: zone2, "
      "command: q2, states: [rooms.T1, rooms.T2], K: [0.5, 8.5], kr: 10.0}",
      "specs=[]"};
  const auto [Ad, Bd] = test::zones_over(h);

  const test::FinishedRun r = test::run_to_end(kZones, heater2);
  const MemoryLog& log = r.trace;
  const std::span<const double> T1 = column(log, "rooms.T1"), T2 = column(log, "rooms.T2");
  const std::span<const double> q2 = column(log, "u.heater2");
  REQUIRE(log.t_s.size() == 241);
  test::TustinPi heater1(3.0, 0.45, h);
  Eigen::Vector2d x = Eigen::Vector2d::Zero(), q = Eigen::Vector2d::Zero();
  for (std::size_t n = 0; n < log.t_s.size(); ++n) {
    const double t = static_cast<double>(n) * h;
    INFO("t = " << t << " s");
    if (n % 2 == 0) q(1) = -K2.dot(x) + kr2 * (t >= 60.0 ? 3.0 : 0.0);
    q(0) = heater1.update(5.0 - x(0));
    CHECK(T1[n] == Approx(x(0)).margin(1e-9));
    CHECK(T2[n] == Approx(x(1)).margin(1e-9));
    CHECK(q2[n] == Approx(q(1)).margin(1e-9));
    x = Ad * x + Bd * q;
  }

  // The autonomous loop over 1 s on [T1, T2, heater1's u and e, q2].
  const auto period = [&](const Eigen::VectorXd& s, bool heater2_ticks) {
    Eigen::Vector2d z = s.head<2>();
    test::TustinPi pi(3.0, 0.45, h);
    pi.u = s(2), pi.e = s(3);
    double u2 = s(4);
    for (int n = 0; n < 2; ++n) {
      if (n == 0 && heater2_ticks) u2 = -K2.dot(z);
      pi.update(-z(0));
      z = Ad * z + Bd * Eigen::Vector2d(pi.u, u2);
    }
    Eigen::VectorXd next(5);
    next << z, pi.u, pi.e, u2;
    return next;
  };
  Eigen::MatrixXd monodromy(5, 5);
  for (Eigen::Index i = 0; i < 5; ++i) monodromy.col(i) = period(Eigen::VectorXd::Unit(5, i), true);
  const MultirateLoopPoles lifted = multirate_loop_poles(r.run->linear_loop());
  REQUIRE(lifted.refusal.empty());
  REQUIRE(lifted.poles.has_value());
  test::check_poles_of_monodromy(lifted.poles->poles, monodromy);

  // Broken at q2 with heater1 closed: from q2 held over 1 s to K2 T at the next tick, on
  // [T1, T2, heater1's u and e] (q2 the input): L(z) = K2 (zI - F)^-1 G.
  const test::BrokenLoop P = test::broken_loop(
      [&](const Eigen::VectorXd& s) { return period(s, false); }, 5, {0, 1, 2, 3}, 4);
  const std::vector<CascadeLoopGain> loops = cascade_loop_gains(r.run->linear_loop());
  REQUIRE(loops.size() == 2);
  REQUIRE(loops[0].gain.has_value());
  CHECK(loops[0].gain->form == "K P_inner(z)");
  Eigen::RowVectorXd K2_on_state = Eigen::RowVectorXd::Zero(4);
  K2_on_state.head<2>() = K2;
  test::check_loop_gain(loops[0].gain->L, P, K2_on_state, [](std::complex<double>) { return 1.0; },
                        1.0, {0.05, 0.3, 1.0, 3.0});  // rad/s, up to pi / T
}

TEST_CASE("a controller's commands' errors name the file, the line and the key",
          "[scenarios][mimo]") {
  const auto fails = [](const std::vector<std::string>& overrides) {
    return test::run_to_end(kFile, overrides);
  };
  CHECK_THROWS_WITH(fails({"controller.commands=[q1]"}),
                    Catch::Contains("two_zone_state_feedback.yaml") &&
                        Catch::Contains("controller.commands: lists the plant inputs of a "
                                        "controller with several commands, two or more"));
  CHECK_THROWS_WITH(fails({"controller.commands=[q1, q1]"}),
                    Catch::Contains("controller.commands: 'q1' is listed twice"));
  CHECK_THROWS_WITH(fails({"controller.commands=[q1, q3]"}),
                    Catch::Contains("controller.commands: 'q3' is not one of plant.inputs"));
  CHECK_THROWS_WITH(fails({"controller.command=q1"}),
                    Catch::Contains("controller.commands: give command or commands, not both"));
  CHECK_THROWS_WITH(fails({"controller.K=[[3.5, 0.5]]"}),
                    Catch::Contains("controller.K: is 1 x 2: 2 commands x 2 states expected"));
  CHECK_THROWS_WITH(fails({"controller.kr=[5.0]"}),
                    Catch::Contains("controller.kr: has 1 gains for 2 commands"));
  CHECK_THROWS_WITH(fails({"controller.poles=[0.5, 0.6]"}),
                    Catch::Contains("controller.poles: with several commands, give K by rows"));
  CHECK_THROWS_WITH(
      fails(
          {"controller={type: pid, period: 0.5, commands: [q1, q2], Kp: 1.0, discretize: tustin}"}),
      Catch::Contains("controller.commands: a 'pid' controller gives 1 command, for 2 plant "
                      "inputs"));
  // In a list: a plant input driven twice, and a reference that is one of several commands.
  CHECK_THROWS_WITH(
      test::run_to_end(kZones, {"controllers.0={name: both, type: state_feedback, period: 1.0, "
                                "commands: [q2, q1], states: [rooms.T1, rooms.T2], "
                                "K: [[0, 1], [1, 0]], kr: [0, 0]}",
                                "controllers.1.reference=setpoint", "specs=[]"}),
      Catch::Contains("controllers.1.command: the plant input 'q1' is driven by controllers.0 "
                      "('both') already"));
  CHECK_THROWS_WITH(
      test::run_to_end(kZones, {"controllers=[{name: both, type: state_feedback, period: 1.0, "
                                "commands: [q2, q1], states: [rooms.T1, rooms.T2], "
                                "K: [[0, 1], [1, 0]], kr: [0, 0]}, "
                                "{name: outer, type: pid, period: 1.0, Kp: 1.0, reference: both}, "
                                "{name: last, type: pid, period: 0.5, Kp: 1.0}]",
                                "specs=[]"}),
      Catch::Contains("controllers.1.reference: 'both' gives several commands"));
}
