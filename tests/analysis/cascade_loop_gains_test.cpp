// scenarios/dc_motor/cascade.yaml's three loops, each broken at its own command with the
// loops inside it closed (analysis/cascade_loop_gains.hpp), against what is worked out here:
// the current loop's L(z) from the motor's matrices written out and Eigen's matrix
// exponential of [[A, B], [0, 0]] T, times the Tustin PI written out; the position loop's
// closed loop 1 + L = 0 against the poles of the whole cascade lifted by
// multirate_loop_poles (checked itself against a hand recursion in
// tests/scenarios/dc_motor_cascade_test.cpp); each loop's crossover against the one the
// scenario's gains were designed for.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "cosim/analysis/cascade_loop_gains.hpp"
#include "cosim/analysis/loop_analysis.hpp"
#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"

using namespace cosim;

namespace {

const std::string kCascade = COSIM_SOURCE_DIR "/scenarios/dc_motor/cascade.yaml";

// The scenario's motor, rotor and current loop.
constexpr double R = 10.0, L = 8.0e-3, k = 0.05, J = 3.5e-7, b = 1.0e-4;
constexpr double T_current = 5.0e-5;  // s
constexpr double Kp_current = 50.0, Ki_current = 62500.0;

// The current loop's L(e^{jwT}) = C(z) Cd (zI - Ad)^-1 Bd, the motor [i, theta, w] from v
// to i sampled through the hold by the exponential of the augmented matrix, and the PI by
// Tustin: C(z) = (b0 z + b1) / (z - 1), b0 = Kp + Ki T/2, b1 = -Kp + Ki T/2.
std::complex<double> current_loop_gain(double w_rad_s) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.block<3, 3>(0, 0) << -R / L, 0.0, -k / L, 0.0, 0.0, 1.0, k / J, 0.0, -b / J;
  M(0, 3) = 1.0 / L;
  const Eigen::Matrix4d E = (M * T_current).exp();
  const Eigen::Matrix3cd Ad = E.block<3, 3>(0, 0).cast<std::complex<double>>();
  const Eigen::Vector3cd Bd = E.block<3, 1>(0, 3).cast<std::complex<double>>();
  const std::complex<double> z = std::exp(std::complex<double>(0.0, w_rad_s * T_current));
  const Eigen::Vector3cd x = (z * Eigen::Matrix3cd::Identity() - Ad).partialPivLu().solve(Bd);
  const double b0 = Kp_current + Ki_current * T_current / 2.0;
  const double b1 = -Kp_current + Ki_current * T_current / 2.0;
  return (b0 * z + b1) / (z - 1.0) * x(0);
}

std::vector<CascadeLoopGain> loops_of(const std::vector<std::string>& overrides = {}) {
  const ScenarioRun run(load_scenario(kCascade, overrides));
  return cascade_loop_gains(run.linear_loop());
}

// The roots of p (descending powers) as the eigenvalues of its companion matrix.
Roots companion_roots(const Eigen::VectorXd& p) {
  const Eigen::Index n = p.size() - 1;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  companion.row(0) = -p.tail(n).transpose() / p(0);
  companion.bottomLeftCorner(n - 1, n - 1).setIdentity();
  const Eigen::VectorXcd eig = companion.eigenvalues();
  return Roots(eig.data(), eig.data() + eig.size());
}

// Below this |z| a pole at the 5 ms period is a mode that has died out within it (the
// current loop's, e^(-6250 rad/s * 5 ms) ~ 1e-14): zero to rounding, with no relative
// accuracy to compare.
constexpr double kDeadPole = 1.0e-6;

Roots live_poles(const Roots& poles) {
  Roots live;
  for (const std::complex<double>& p : poles) {
    if (std::abs(p) > kDeadPole) live.push_back(p);
  }
  return live;
}

}  // namespace

TEST_CASE("the innermost loop's gain is its PI times the motor sampled through the hold, to 1e-9",
          "[analysis][cascade]") {
  const std::vector<CascadeLoopGain> loops = loops_of();
  REQUIRE(loops.size() == 3);
  const CascadeLoopGain& current = loops[2];
  CHECK(current.name == "current");
  CHECK(current.period_s == T_current);
  REQUIRE(current.gain);
  CHECK(current.gain->form == "C(z) P_zoh(z)");
  CHECK(current.gain->L.period_s == T_current);
  for (const double w : {10.0, 300.0, 6250.0, 3.0e4, 6.0e4}) {
    INFO("w = " << w << " rad/s");
    const std::complex<double> expected = current_loop_gain(w);
    const std::complex<double> got =
        evaluate(current.gain->L, std::exp(std::complex<double>(0.0, w * T_current)));
    CHECK(std::abs(got - expected) <= 1e-9 * std::abs(expected));
  }
}

TEST_CASE(
    "the innermost loop's reported margins are where its worked-out gain crosses 1 and "
    "-180 deg",
    "[analysis][cascade]") {
  const ScenarioRun run(load_scenario(kCascade));
  const LoopAnalysis a = analyze_loop(run);
  REQUIRE(a.cascade_loops.size() == 3);
  REQUIRE(a.cascade_loops[2].loop_gain);
  const StabilityMargins& m = a.cascade_loops[2].loop_gain->margins;
  REQUIRE(m.gain_crossover_rad_s);
  REQUIRE(m.phase_margin_deg);
  const std::complex<double> at_gc = current_loop_gain(*m.gain_crossover_rad_s);
  CHECK(std::abs(at_gc) == Approx(1.0).epsilon(1e-8));
  CHECK(*m.phase_margin_deg ==
        Approx(180.0 + std::arg(at_gc) * 180.0 / std::numbers::pi).epsilon(1e-8));
  REQUIRE(m.phase_crossover_rad_s);
  REQUIRE(m.gain_margin_db);
  const std::complex<double> at_pc = current_loop_gain(*m.phase_crossover_rad_s);
  CHECK(std::abs(std::arg(-at_pc)) <= 1e-8);
  CHECK(*m.gain_margin_db == Approx(-20.0 * std::log10(std::abs(at_pc))).epsilon(1e-8));
}

TEST_CASE(
    "the outer loop closed, 1 + L(z) = 0 at 5 ms, has the poles of the whole cascade lifted "
    "to 5 ms, to 1e-7",
    "[analysis][cascade]") {
  const ScenarioRun run(load_scenario(kCascade));
  const std::vector<CascadeLoopGain> loops = cascade_loop_gains(run.linear_loop());
  REQUIRE(loops.size() == 3);
  const CascadeLoopGain& position = loops[0];
  CHECK(position.name == "position");
  CHECK(position.period_s == 5.0e-3);
  REQUIRE(position.gain);
  CHECK(position.gain->form == "C(z) P_inner(z)");
  // The position loop is the outermost: closing it closes the whole cascade, whose lifted
  // period is its own.
  const MultirateLoopPoles lifted = multirate_loop_poles(run.linear_loop());
  REQUIRE(lifted.poles);
  REQUIRE(lifted.poles->period_s == position.period_s);
  const TransferFunction& Lz = position.gain->L;
  Eigen::VectorXd characteristic = Lz.den;  // den + num, num padded to den's length
  characteristic.tail(Lz.num.size()) += Lz.num;
  const Roots closed = companion_roots(characteristic);
  // Both have the motor's three states and one per PI (the position P has none); the
  // current loop's modes have died out within 5 ms, so compare the others: each of the
  // loop's with the nearest lifted pole.
  CHECK(closed.size() == lifted.poles->poles.size());
  const Roots live = live_poles(closed);
  Roots reference = live_poles(lifted.poles->poles);
  REQUIRE(live.size() == reference.size());
  CHECK(live.size() >= 3);
  for (const std::complex<double>& p : live) {
    const auto nearest = std::min_element(
        reference.begin(), reference.end(),
        [&](const auto& m, const auto& n) { return std::abs(m - p) < std::abs(n - p); });
    INFO("pole " << p << ", nearest lifted " << *nearest);
    CHECK(std::abs(*nearest - p) <= 1e-7 * std::abs(*nearest));
    reference.erase(nearest);
  }
}

TEST_CASE(
    "the cascade's three loops have positive margins and cross over near the frequencies "
    "their gains were designed for",
    "[analysis][cascade]") {
  const ScenarioRun run(load_scenario(kCascade));
  const LoopAnalysis a = analyze_loop(run);
  // The scenario's design (its comments): current Kp/L = 6250 rad/s, speed k Kp/J = 600
  // rad/s, position Kp = 30 rad/s; each loop's sampling and the loop inside it move them a
  // little.
  const std::vector<std::pair<std::string, double>> designed{
      {"position", 30.0}, {"speed", 600.0}, {"current", 6250.0}};
  REQUIRE(a.cascade_loops.size() == designed.size());
  for (std::size_t i = 0; i < designed.size(); ++i) {
    const CascadeLoopAnalysis& l = a.cascade_loops[i];
    INFO(l.name);
    CHECK(l.name == designed[i].first);
    REQUIRE(l.loop_gain);
    const StabilityMargins& m = l.loop_gain->margins;
    REQUIRE(m.gain_crossover_rad_s);
    CHECK(*m.gain_crossover_rad_s == Approx(designed[i].second).epsilon(0.1));
    REQUIRE(m.phase_margin_deg);
    CHECK(*m.phase_margin_deg > 45.0);
    CHECK(*m.phase_margin_deg < 90.0);
    REQUIRE(m.gain_margin_db);
    CHECK(std::isfinite(*m.gain_margin_db));
    CHECK(*m.gain_margin_db > 6.0);
  }
  CHECK(!a.loop_gain);  // the whole has no one loop gain
}

TEST_CASE("a cascade's loop without a loop gain says why", "[analysis][cascade]") {
  {
    // An inner loop's jitter spoils every loop around it; the loops inside it keep theirs.
    const std::vector<CascadeLoopGain> loops = loops_of({"controllers.1.jitter={max: 1.0e-5}"});
    CHECK(loops[0].refusal == "the controller 'speed' has tick jitter");
    CHECK(!loops[0].gain);
    CHECK(loops[1].refusal == "the controller 'speed' has tick jitter");
    CHECK(loops[2].gain);
    CHECK(loops[2].refusal.empty());
  }
  {
    // A computation delay and an offset are modelled (tests/scenarios/lifted_timing_test.cpp).
    for (const char* timing : {"controllers.1.delay=1.0e-4", "controllers.1.offset=1.0e-4"}) {
      INFO(timing);
      for (const CascadeLoopGain& loop : loops_of({timing})) CHECK(loop.gain);
    }
  }
  {
    // An outer loop's hold is outside the loops inside it.
    const std::vector<CascadeLoopGain> loops = loops_of({"controllers.0.hold=foh"});
    CHECK(loops[0].refusal == "the controller 'position' has a foh hold");
    CHECK(loops[1].gain);
    CHECK(loops[2].gain);
  }
  {
    const std::vector<CascadeLoopGain> loops = loops_of({"controllers.2.period=4.9999e-5"});
    CHECK(loops[1].refusal ==
          "the period of the controller 'current' (4.9999e-05 s) does not divide that of the "
          "controller 'speed' (0.0005 s): the loops inside it would not repeat over each of "
          "its periods");
    CHECK_THAT(loops[0].refusal, Catch::Contains("does not divide that of the controller "
                                                 "'position' (0.005 s)"));
    CHECK(loops[2].gain);
  }
  {
    // The speed loop on the set-point: the position loop's output goes nowhere.
    const std::vector<CascadeLoopGain> loops = loops_of({"controllers.1.reference=setpoint"});
    CHECK(loops[0].refusal ==
          "no chain of controllers inside the controller 'position' takes its output as "
          "reference: it drives nothing");
    CHECK(loops[1].gain);
  }
  {
    // 6 s over the current loop's 50 us: 120000 ticks.
    const std::vector<CascadeLoopGain> loops = loops_of({"controllers.0.period=6.0"});
    CHECK(loops[0].refusal ==
          "the period of the controller 'position' spans more than 100000 ticks of the "
          "controller 'current'");
    CHECK(loops[1].gain);
  }
}
