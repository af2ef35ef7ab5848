// scenarios/generic/two_zone_observer.yaml: one state feedback driving both heaters of the
// two zones from an observer that reads zone 1's temperature alone. Against the test's own
// recursion on the zones' exact discretization (Eigen's expm over 0.5 s) with the observer's
// current form written out here: every logged sample, the lifted poles (the design's and the
// observer's, by separation), each heater's loop broken at its command, both broken at once
// (the return difference), and the loop at rest.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "cosim/analysis/cascade_loop_gains.hpp"
#include "cosim/analysis/final_value.hpp"
#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/analysis/operating_point.hpp"
#include "cosim/analysis/stability.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "tests/scenarios/broken_loop.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/scenarios/return_difference_check.hpp"
#include "tests/scenarios/trace_column.hpp"
#include "tests/scenarios/two_zones.hpp"

using namespace cosim;
using test::column;

namespace {

const std::string kFile = COSIM_SOURCE_DIR "/scenarios/generic/two_zone_observer.yaml";
constexpr double T = 0.5, kSetpoint = 5.0;  // s, K
const Eigen::RowVector2d kC(1.0, 0.0);      // y = T1

Eigen::Matrix2d gains() { return (Eigen::Matrix2d() << 3.5, 0.5, 0.5, 8.5).finished(); }

// The observer gain the run designed (summary.json's controller.observer.L), which the
// first test case checks against the poles asked for.
Eigen::Vector2d designed_L(const ScenarioRun& run) {
  const std::vector<double> L = run.controller_description().at("observer").at("L");
  REQUIRE(L.size() == 2);
  return {L[0], L[1]};
}

// The loop over one period from just before a tick, r = 0, on s = [T; x_bar] (the current
// form's prediction) and the commands written at the break: at the tick x_hat = x_bar +
// L (C T - C x_bar), the observer computes u_c = -K x_hat and predicts x_bar' = Ad x_hat +
// Bd u_c; the plant moves under u, u_c where no command is broken. -u_c at the next tick,
// K x_hat, is Y s with Y = K [L C, I - L C].
struct ObservedZones {
  Eigen::Matrix2d Ad, Bd, K;
  Eigen::Vector2d L;

  Eigen::Matrix4d F(const std::vector<bool>& broken) const {
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    const Eigen::Matrix2d x_hat_of_T = L * kC, x_hat_of_bar = Eigen::Matrix2d::Identity() - L * kC;
    Eigen::Matrix2d closed = K;  // the rows of the commands the observer writes
    for (Eigen::Index i = 0; i < 2; ++i) {
      if (broken[static_cast<std::size_t>(i)]) closed.row(i).setZero();
    }
    M.topLeftCorner<2, 2>() = Ad - Bd * closed * x_hat_of_T;
    M.topRightCorner<2, 2>() = -Bd * closed * x_hat_of_bar;
    M.bottomLeftCorner<2, 2>() = (Ad - Bd * K) * x_hat_of_T;
    M.bottomRightCorner<2, 2>() = (Ad - Bd * K) * x_hat_of_bar;
    return M;
  }
  Eigen::Matrix<double, 2, 4> Y() const {
    Eigen::Matrix<double, 2, 4> y;
    y << K * L * kC, K * (Eigen::Matrix2d::Identity() - L * kC);
    return y;
  }
};

ObservedZones observed_zones(const ScenarioRun& run) {
  const auto [Ad, Bd] = test::zones_over(T);
  return {Ad, Bd, gains(), designed_L(run)};
}

}  // namespace

TEST_CASE("both heaters from an observer of zone 1 run as the exact recursion does",
          "[scenarios][mimo][observer]") {
  const test::FinishedRun r = test::run_to_end(kFile);
  const ObservedZones z = observed_zones(*r.run);
  // The designed L puts the current form's error matrix Ad - L C Ad at the poles asked for.
  const Eigen::Vector2cd error_poles = Eigen::Matrix2d(z.Ad - z.L * kC * z.Ad).eigenvalues();
  const double p0 = std::min(error_poles(0).real(), error_poles(1).real());
  const double p1 = std::max(error_poles(0).real(), error_poles(1).real());
  CHECK(std::abs(error_poles(0).imag()) < 1e-12);
  CHECK(p0 == Approx(std::exp(-1.0 * T)).epsilon(1e-9));
  CHECK(p1 == Approx(std::exp(-0.8 * T)).epsilon(1e-9));

  const Eigen::Vector2d kr(5.0, 10.0);
  const MemoryLog& log = r.trace;
  const std::span<const double> T1 = column(log, "rooms.T1"), T2 = column(log, "rooms.T2");
  const std::span<const double> q1 = column(log, "u.q1"), q2 = column(log, "u.q2");
  REQUIRE(log.t_s.size() == 61);
  Eigen::Vector2d x(1.0, -1.0), x_hat = Eigen::Vector2d::Zero(), q = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < log.t_s.size(); ++k) {
    INFO("t = " << log.t_s[k] << " s");
    // x_bar(0) is the initial estimate; then the prediction from the last tick.
    const Eigen::Vector2d x_bar = k == 0 ? x_hat : Eigen::Vector2d(z.Ad * x_hat + z.Bd * q);
    x_hat = x_bar + z.L * (kC.dot(x) - kC.dot(x_bar));
    q = -z.K * x_hat + kr * kSetpoint;
    CHECK(T1[k] == Approx(x(0)).margin(1e-7));
    CHECK(T2[k] == Approx(x(1)).margin(1e-7));
    CHECK(q1[k] == Approx(q(0)).margin(1e-6));
    CHECK(q2[k] == Approx(q(1)).margin(1e-6));
    x = z.Ad * x + z.Bd * q;
  }
  // The estimate has caught up and both zones are at the set-point, as kr was chosen for.
  CHECK(x(0) == Approx(kSetpoint).margin(1e-4));
  CHECK(x(1) == Approx(kSetpoint).margin(1e-4));
  for (const SpecVerdict& v : r.verdicts) {
    INFO(v.spec.metric << " = " << v.value);
    CHECK(v.pass);
  }
}

TEST_CASE(
    "the lifted loop of an observer with two commands has the design's and the observer's "
    "poles",
    "[scenarios][mimo][observer]") {
  const ScenarioRun run(load_scenario(kFile));
  const ObservedZones z = observed_zones(run);
  const MultirateLoopPoles lifted = multirate_loop_poles(run.linear_loop());
  REQUIRE(lifted.refusal.empty());
  REQUIRE(lifted.poles.has_value());
  CHECK(lifted.poles->period_s == T);
  // The recursion's own monodromy, nothing broken.
  test::check_poles_of_monodromy(lifted.poles->poles, z.F({false, false}));
  // Which by separation are eig(Ad - Bd K) (the full-state design's, 0.759978 and 0.753772)
  // and the observer's exp(-0.8 T), exp(-1.0 T), besides poles at 0.
  const Eigen::Vector2cd design = Eigen::Matrix2d(z.Ad - z.Bd * z.K).eigenvalues();
  REQUIRE(design.imag().isZero(0.0));
  const Eigen::Vector4d expected(design(0).real(), design(1).real(), std::exp(-0.8 * T),
                                 std::exp(-1.0 * T));
  test::check_poles_of_monodromy(lifted.poles->poles, Eigen::MatrixXd(expected.asDiagonal()));
}

TEST_CASE("each heater's loop broken at its command has the recursion's gain, the other closed",
          "[scenarios][mimo][observer]") {
  const ScenarioRun run(load_scenario(kFile));
  const ObservedZones z = observed_zones(run);
  const std::vector<CascadeLoopGain> loops = cascade_loop_gains(run.linear_loop());
  REQUIRE(loops.size() == 2);
  for (Eigen::Index i = 0; i < 2; ++i) {
    const CascadeLoopGain& loop = loops[static_cast<std::size_t>(i)];
    INFO("broken at q" << i + 1);
    CHECK(loop.command == (i == 0 ? "q1" : "q2"));
    REQUIRE(loop.refusal.empty());
    REQUIRE(loop.gain.has_value());
    CHECK(loop.gain->form == "C_obs(z) P_inner(z)");
    std::vector<bool> broken(2, false);
    broken[static_cast<std::size_t>(i)] = true;
    Eigen::VectorXd G = Eigen::VectorXd::Zero(4);
    G.head<2>() = z.Bd.col(i);  // the command held at the break moves the plant only
    const test::BrokenLoop P{z.F(broken), G};
    test::check_loop_gain(loop.gain->L, P, z.Y().row(i), [](std::complex<double>) { return 1.0; },
                          T, {0.05, 0.3, 1.0, 3.0, 6.0});  // rad/s, up to pi / T
  }
}

TEST_CASE("both heaters broken at once: the observer's return difference",
          "[scenarios][mimo][observer]") {
  // L(z) = Y (zI - F)^-1 G with every command broken, G the plant's Bd: its least singular
  // value over (0, pi/T] against a scan of 20000 frequencies, by an eigen-solve of
  // (I + L)^H (I + L).
  const ScenarioRun run(load_scenario(kFile));
  const ObservedZones z = observed_zones(run);
  const Eigen::Matrix4d F = z.F({true, true});
  Eigen::Matrix<double, 4, 2> G = Eigen::Matrix<double, 4, 2>::Zero();
  G.topRows<2>() = z.Bd;
  const std::vector<ReturnDifference> d = return_differences(run.linear_loop());
  REQUIRE(d.size() == 1);
  test::check_least_singular_value(d[0], {F, G, z.Y(), T});
}

TEST_CASE("the observer's loop over both heaters rests where the state feedback's does",
          "[scenarios][mimo][observer]") {
  // At rest the estimate is the state: A T + B q = 0 with q = -K T + kr r.
  const Eigen::Matrix2d A = test::zones_A(), B = test::zones_B(), K = gains();
  const Eigen::Vector2d kr(5.0, 10.0);
  const Eigen::Vector2d x = -(A - B * K).partialPivLu().solve(B * kr * kSetpoint);
  const Eigen::Vector2d q = -K * x + kr * kSetpoint;
  const test::FinishedRun r = test::run_to_end(kFile);
  const OperatingPoint op = operating_point(*r.run);
  test::check_rest(op, x, q);
  const FinalValue f = final_value(*r.run, run_stability(*r.run));
  CHECK(f.exact);
  CHECK(f.value == Approx(x(0)).epsilon(1e-12));
}

TEST_CASE("an observer with several commands takes K by rows and its own poles",
          "[scenarios][mimo][observer]") {
  // Placing the loop's poles is still refused over two inputs; L given instead of the
  // observer's poles runs, and a K of the wrong shape names its key.
  const auto build = [](const std::string& set) { ScenarioRun(load_scenario(kFile, {set})); };
  CHECK_THROWS_WITH(build("controller.poles=[0.5, 0.6]"),
                    Catch::Contains("two_zone_observer.yaml") &&
                        Catch::Contains("controller.poles") &&
                        Catch::Contains("the poles do not fix a gain over several inputs"));
  CHECK_THROWS_WITH(
      build("controller.K=[[3.5, 0.5]]"),
      Catch::Contains("controller.K") && Catch::Contains("2 commands x 2 states expected"));
  const ScenarioRun designed(load_scenario(kFile));
  const Eigen::Vector2d L = designed_L(designed);
  const test::FinishedRun given =
      test::run_to_end(kFile, {"controller.observer={form: current, L: [" +
                               exact_number_text(L(0)) + ", " + exact_number_text(L(1)) + "]}"});
  const test::FinishedRun placed = test::run_to_end(kFile);
  REQUIRE(given.trace.y.size() == placed.trace.y.size());
  for (std::size_t k = 0; k < given.trace.y.size(); ++k)
    CHECK(given.trace.y[k] == Approx(placed.trace.y[k]).margin(1e-12));
}
