// A controller with several commands, each to a hold and a plant input of its own: state
// feedback u = -K x + kr r over the two heaters of two coupled thermal zones (the plant of
// scenarios/generic/two_zone_temperature.yaml). Every tick against the recursion on the
// plant's exact discretization by Eigen's expm, with the holds written at the tick and,
// with a computation delay, both at t + delay.
#include <catch2/catch.hpp>

#include "cosim/controllers/state_feedback.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/models/lti_component.hpp"
#include "tests/engine/run_options.hpp"
#include "tests/scenarios/two_zones.hpp"

using namespace cosim;

namespace {

constexpr double T = 0.5;  // s
const Eigen::Matrix2d kA = test::zones_A();
const Eigen::Matrix2d kB = test::zones_B();
// Both zones' continuous poles at -0.5 1/s, K = B^-1 (A + 0.5 I), and unit DC gain there.
const Eigen::Matrix2d kK = kB.inverse() * (kA + 0.5 * Eigen::Matrix2d::Identity());
const Eigen::Vector2d kKr(5.0, 10.0);

struct Zones {
  Plant plant;
  std::size_t q1 = 0, q2 = 0;
  Zones() {
    plant.add(std::make_unique<LtiComponent>(
        "rooms", LinearBlock{kA, kB, Eigen::Matrix2d::Identity(), Eigen::Matrix2d::Zero()},
        LinearPortNames{{"T1", "T2"}, {"q1", "q2"}, {"T1", "T2"}}));
    q1 = plant.connect_input("q1", "rooms.q1");
    q2 = plant.connect_input("q2", "rooms.q2");
    plant.finalize();
  }
};

ControlTask heaters_task(const Zones& z, double delay_s) {
  ControlTask task{PeriodicTask(seconds_to_simtime(T), 0),
                   seconds_to_simtime(delay_s),
                   std::make_unique<StateFeedback>(Eigen::MatrixXd(kK), Eigen::VectorXd(kKr)),
                   {Sampler(Sampler::Source::state, 0), Sampler(Sampler::Source::state, 1)},
                   z.q1,
                   {z.q2}};
  return task;
}

}  // namespace

TEST_CASE("a controller's several commands each drive their own plant input", "[engine][mimo]") {
  const double delay_s = GENERATE(0.0, 0.2);
  INFO("delay " << delay_s << " s");
  Zones z;
  Simulator sim(z.plant, {0.0, 0.0}, test::run_options(20.0, T));
  sim.set_reference(step_signal(4.0, 0.0));
  sim.set_output(0, nullptr);
  sim.set_command_input(z.q1);
  sim.add_control_task(heaters_task(z, delay_s));
  sim.add_command_columns({"u.q1", "u.q2"});
  MemoryLog log;
  sim.add_observer(log);
  const RunStats stats = sim.run();
  CHECK(stats.controller_ticks == 41);

  const auto [Ad_delay, Bd_delay] = test::zones_over(delay_s);
  const auto [Ad_rest, Bd_rest] = test::zones_over(T - delay_s);
  Eigen::Vector2d x = Eigen::Vector2d::Zero(), held = Eigen::Vector2d::Zero();
  REQUIRE(log.t_s.size() == 41);
  const std::size_t u1 = 2, u2 = 3;  // the command columns after the two states
  for (std::size_t k = 0; k < log.t_s.size(); ++k) {
    INFO("t = " << log.t_s[k] << " s");
    CHECK(log.states[0][k] == Approx(x(0)).margin(1e-9));
    CHECK(log.states[1][k] == Approx(x(1)).margin(1e-9));
    const Eigen::Vector2d u = -kK * x + kKr * 4.0;
    // The row at a tick shows the holds from t on: the new commands, or with a delay the
    // ones still held.
    const Eigen::Vector2d shown = delay_s == 0.0 ? u : held;
    CHECK(log.states[u1][k] == Approx(shown(0)).margin(1e-9));
    CHECK(log.states[u2][k] == Approx(shown(1)).margin(1e-9));
    x = Ad_delay * x + Bd_delay * held;
    held = u;
    x = Ad_rest * x + Bd_rest * held;
  }
}

TEST_CASE("a controller's several commands are checked against the plant inputs given",
          "[engine][mimo]") {
  Zones z;
  Simulator sim(z.plant, {0.0, 0.0}, test::run_options(1.0, T));
  ControlTask one_input = heaters_task(z, 0.0);
  one_input.further_inputs.clear();
  CHECK_THROWS_WITH(sim.add_control_task(std::move(one_input)),
                    "a controller with 2 commands drives a plant input with each");
  ControlTask twice = heaters_task(z, 0.0);
  twice.further_inputs = {z.q1};
  CHECK_THROWS_WITH(sim.add_control_task(std::move(twice)),
                    "a controller drives a plant input with two of its commands");
  const std::size_t task = sim.add_control_task(heaters_task(z, 0.0));
  CHECK_THROWS_AS(sim.set_task_hold(task, HoldKind::first_order), InputError);
  CHECK_THROWS_WITH(sim.add_command_columns({"u"}), "1 command column names for 2 commands");
}
