// Offsets and computation delays in the lifted loop: scenarios/generic/two_zone_temperature.yaml
// with heater2 (1 s) ticking at 0.25 + k s and heater1 (0.5 s) writing its command 0.1 s
// after each tick. Every output point against the recursion written here on the 0.05 s grid
// all instants fall on (the zones by Eigen's expm over 0.05 s, each PI a Tustin difference
// equation; at an instant the delayed write first, then the ticks in task order, as
// docs/timing.md orders them), and the lifted poles over 1 s against that recursion's
// monodromy; heater2's loop gain, broken at its offset ticks with heater1 closed, against the
// recursion broken at q2, and heater1's, broken at its delayed command, against the recursion
// broken at its pending command.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "cosim/analysis/cascade_loop_gains.hpp"
#include "cosim/analysis/multirate_poles.hpp"
#include "tests/scenarios/broken_loop.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/scenarios/trace_column.hpp"
#include "tests/scenarios/tustin_pi.hpp"
#include "tests/scenarios/two_zones.hpp"

using namespace cosim;
using test::column;
using test::TustinPi;

namespace {

const std::string kZones = COSIM_SOURCE_DIR "/scenarios/generic/two_zone_temperature.yaml";
const std::vector<std::string> kTiming = {"controllers.0.offset=0.25", "controllers.1.delay=0.1"};
constexpr double kStep_s = 0.05;
constexpr int kHeater1 = 10, kWrite1 = 2, kHeater2 = 20, kOffset2 = 5;  // in grid steps

// The loop on the grid: state [T1, T2], both PIs, heater1's pending command and both holds;
// heater2 every `heater2_steps`.
struct Recursion {
  explicit Recursion(int heater2_every = kHeater2)
      : heater2_steps(heater2_every), heater2{6.0, 0.45, heater2_every * kStep_s} {}
  int heater2_steps;
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  TustinPi heater1{3.0, 0.45, 0.5}, heater2;
  double pending1 = 0.0, q1 = 0.0, q2 = 0.0;

  // The events of grid instant n (set-points r1, r2): the delayed write, then the ticks of
  // the heaters that tick.
  void step(int n, double r1, double r2, bool heater1_ticks = true, bool heater2_ticks = true) {
    if (n % kHeater1 == kWrite1) q1 = pending1;
    if (heater2_ticks && n % heater2_steps == kOffset2) q2 = heater2.update(r2 - x(1));
    if (heater1_ticks && n % kHeater1 == 0) pending1 = heater1.update(r1 - x(0));
  }
  void advance(const test::ZoneStep& zones) {
    x = zones.Ad * x + zones.Bd * Eigen::Vector2d(q1, q2);
  }

  Eigen::VectorXd state() const {
    Eigen::VectorXd s(9);
    s << x, heater1.u, heater1.e, heater2.u, heater2.e, pending1, q1, q2;
    return s;
  }
  static Recursion from(const Eigen::VectorXd& s, int heater2_every = kHeater2) {
    Recursion r(heater2_every);
    r.x = s.head<2>();
    r.heater1.u = s(2), r.heater1.e = s(3), r.heater2.u = s(4), r.heater2.e = s(5);
    r.pending1 = s(6), r.q1 = s(7), r.q2 = s(8);
    return r;
  }
};

}  // namespace

TEST_CASE("an offset and a computation delay in a lifted loop follow the grid recursion",
          "[scenarios][mimo]") {
  const test::FinishedRun r = test::run_to_end(kZones, kTiming);
  const MemoryLog& log = r.trace;
  const test::ZoneStep zones = test::zones_over(kStep_s);
  const std::span<const double> T1 = column(log, "rooms.T1"), T2 = column(log, "rooms.T2");
  const std::span<const double> q1 = column(log, "u.heater1"), q2 = column(log, "u.heater2");
  // The state at each grid instant, after its events.
  Recursion loop;
  std::vector<Eigen::VectorXd> after_events;
  for (int n = 0; n <= 2400; ++n) {
    loop.step(n, 5.0, n * kStep_s >= 60.0 - 1e-9 ? 3.0 : 0.0);
    after_events.push_back(loop.state());
    loop.advance(zones);
  }
  REQUIRE(log.t_s.size() > 241);  // the log points and heater2's ticks between them
  for (std::size_t row = 0; row < log.t_s.size(); ++row) {
    const long n = std::lround(log.t_s[row] / kStep_s);
    INFO("t = " << log.t_s[row] << " s");
    REQUIRE(std::abs(log.t_s[row] - static_cast<double>(n) * kStep_s) < 1e-12);
    const Eigen::VectorXd& s = after_events[static_cast<std::size_t>(n)];
    CHECK(T1[row] == Approx(s(0)).margin(1e-9));
    CHECK(T2[row] == Approx(s(1)).margin(1e-9));
    CHECK(q1[row] == Approx(s(7)).margin(1e-9));
    CHECK(q2[row] == Approx(s(8)).margin(1e-9));
  }
}

TEST_CASE("the lifted poles with an offset and a delay are the grid recursion's",
          "[scenarios][mimo]") {
  const test::ZoneStep zones = test::zones_over(kStep_s);
  // The autonomous loop over 1 s, from just before t = 0.
  const auto period = [&](const Eigen::VectorXd& s, bool heater2_ticks) {
    Recursion loop = Recursion::from(s);
    for (int n = 0; n < kHeater2; ++n) {
      loop.step(n, 0.0, 0.0, true, heater2_ticks);
      loop.advance(zones);
    }
    return loop.state();
  };
  Eigen::MatrixXd monodromy(9, 9);
  for (Eigen::Index i = 0; i < 9; ++i) monodromy.col(i) = period(Eigen::VectorXd::Unit(9, i), true);
  const ScenarioRun run(load_scenario(kZones, kTiming));
  const MultirateLoopPoles lifted = multirate_loop_poles(run.linear_loop());
  REQUIRE(lifted.refusal.empty());
  REQUIRE(lifted.poles.has_value());
  CHECK(lifted.poles->period_s == 1.0);
  test::check_poles_of_monodromy(lifted.poles->poles, monodromy);

  // Broken at q2 from heater2's tick at 0.25 s to its next, heater1 closed: on the
  // recursion's state without heater2's (its hold the input), L = C_2(z) T2 (zI - F)^-1 G.
  const auto broken = [&](const Eigen::VectorXd& s) {
    Recursion loop = Recursion::from(s);
    for (int n = kOffset2; n < kOffset2 + kHeater2; ++n) {
      loop.step(n, 0.0, 0.0, true, false);
      loop.advance(zones);
    }
    return loop.state();
  };
  // The states heater1's loop and the plant move: T1, T2, heater1's u and e, pending1, q1.
  const test::BrokenLoop P = test::broken_loop(broken, 9, {0, 1, 2, 3, 6, 7}, 8);  // q2 held
  const std::vector<CascadeLoopGain> loops = cascade_loop_gains(run.linear_loop());
  REQUIRE(loops.size() == 2);
  REQUIRE(loops[0].gain.has_value());
  const TustinPi heater2(6.0, 0.45, 1.0);
  test::check_loop_gain(loops[0].gain->L, P, Eigen::RowVectorXd::Unit(6, 1),
                        [&](std::complex<double> z) { return heater2.at(z); }, 1.0,
                        {0.05, 0.3, 1.0, 3.0});  // rad/s, up to pi / T
  // heater1's own loop would have heater2's close around it every other period.
  CHECK_FALSE(loops[1].gain.has_value());
}

TEST_CASE("a loop broken at a delayed command has the grid recursion's gain", "[scenarios][mimo]") {
  // heater2 every 0.5 s too (at 0.25 + k 0.5 s), so heater1's loop has a gain: broken at its
  // tick at 0, its command goes to its pending command, written at 0.1 s; heater2 closed.
  // On [T1, T2, heater2's u and e, q1, q2] (q1 the old hold, a state with the delay) with
  // the pending command the input: L = C_1(z) T1 (zI - F)^-1 G.
  std::vector<std::string> timing = kTiming;
  timing.push_back("controllers.0.period=0.5");
  const test::ZoneStep zones = test::zones_over(kStep_s);
  const auto broken = [&](const Eigen::VectorXd& s) {
    Recursion loop = Recursion::from(s, kHeater1);
    for (int n = 0; n < kHeater1; ++n) {
      loop.step(n, 0.0, 0.0, false, true);
      loop.advance(zones);
    }
    return loop.state();
  };
  const test::BrokenLoop P = test::broken_loop(broken, 9, {0, 1, 4, 5, 7, 8}, 6);  // pending1
  const ScenarioRun run(load_scenario(kZones, timing));
  const std::vector<CascadeLoopGain> loops = cascade_loop_gains(run.linear_loop());
  REQUIRE(loops.size() == 2);
  REQUIRE(loops[1].gain.has_value());
  CHECK(loops[1].period_s == 0.5);
  const TustinPi heater1(3.0, 0.45, 0.5);
  test::check_loop_gain(loops[1].gain->L, P, Eigen::RowVectorXd::Unit(6, 0),
                        [&](std::complex<double> z) { return heater1.at(z); }, 0.5,
                        {0.05, 0.3, 1.0, 3.0, 6.0});  // rad/s, up to pi / T
}
