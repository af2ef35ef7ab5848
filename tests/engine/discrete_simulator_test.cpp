// A discrete plant run by the Simulator, against recursions worked by hand: the order
// sample -> compute -> hold -> observe -> advance at each tick, Kronecker impulses on the
// input, the input taken at the ticks only, the refusals, and no integrator.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "cosim/core/error.hpp"
#include "cosim/engine/discrete_plant.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/simulator.hpp"

using namespace cosim;

namespace {

// x(k+1) = a x(k) + b u(k), y(k) = x(k) + d u(k).
StateSpacePlant first_order(double a, double b, double x0, double d = 0.0) {
  return StateSpacePlant(Eigen::MatrixXd::Constant(1, 1, a), Eigen::VectorXd::Constant(1, b),
                         Eigen::RowVectorXd::Ones(1), d, Eigen::VectorXd::Constant(1, x0));
}

// u = kp (r - y), y as sampled at the tick.
class Proportional final : public DiscreteController {
 public:
  explicit Proportional(double kp) : kp_(kp) {}
  std::size_t measurement_count() const override { return 1; }
  double update(double r, std::span<const double> y) override { return kp_ * (r - y[0]); }
  nlohmann::json describe() const override { return nlohmann::json::object(); }

 private:
  double kp_;
};

// Commands 1, 2, 3, ... at its ticks, whatever it measures.
class Counter final : public DiscreteController {
 public:
  std::size_t measurement_count() const override { return 0; }
  double update(double, std::span<const double>) override { return ++count_; }
  nlohmann::json describe() const override { return nlohmann::json::object(); }

 private:
  double count_ = 0.0;
};

ControlTask task_at(double period_s, std::unique_ptr<DiscreteController> c, double delay_s = 0.0) {
  std::vector<Sampler> samplers;
  if (c->measurement_count() == 1) samplers.emplace_back(Sampler::Source::output, 0);
  return {PeriodicTask(seconds_to_simtime(period_s), 0), seconds_to_simtime(delay_s), std::move(c),
          std::move(samplers), 0};
}

// Six samples of `plant` at period T under one control task driving its input.
MemoryLog run_six_ticks(DiscretePlant& plant, double T, ControlTask task) {
  Simulator sim(plant, T, 6);
  sim.set_output(0, nullptr);
  sim.set_command_input(0);
  sim.add_control_task(std::move(task));
  MemoryLog log;
  sim.add_observer(log);
  sim.run();
  return log;
}

}  // namespace

TEST_CASE("a discrete plant under u = kp (r - y): y(k+1) = (a - b kp) y(k) + b kp r",
          "[simulator][discrete]") {
  // a = 0.5, b = 1, kp = 0.25, r = 1, y(0) = 2: y(k+1) = 0.25 y(k) + 0.25, so
  // y(k) = 1/3 + (5/3) 0.25^k and u(k) = 0.25 (1 - y(k)). A controller that saw y(k+1),
  // a plant that moved with u(k-1), or a trace row after the move would all differ.
  StateSpacePlant plant = first_order(0.5, 1.0, 2.0);
  const double T = 0.1;
  Simulator sim(plant, T, 11);
  sim.set_reference(step_signal(1.0, 0.0));
  sim.set_output(0, nullptr);
  sim.set_command_input(0);
  sim.add_control_task(task_at(T, std::make_unique<Proportional>(0.25)));
  MemoryLog log;
  sim.add_observer(log);
  const RunStats stats = sim.run();

  REQUIRE(log.state_names == std::vector<std::string>{"k", "x1"});
  REQUIRE(log.t_s.size() == 11);  // every sample a log point, nothing in between
  for (std::size_t k = 0; k < 11; ++k) {
    INFO("k = " << k);
    const double y = 1.0 / 3.0 + 5.0 / 3.0 * std::pow(0.25, static_cast<double>(k));
    CHECK(log.t_s[k] == simtime_to_seconds(static_cast<SimTime>(k) * seconds_to_simtime(T)));
    CHECK(log.r[k] == 1.0);
    CHECK(log.y[k] == Approx(y).margin(1e-15));
    CHECK(log.y_meas[k] == log.y[k]);
    CHECK(log.u[k] == Approx(0.25 * (1.0 - y)).margin(1e-15));
    CHECK(log.states[0][k] == static_cast<double>(k));
    CHECK(log.states[1][k] == log.y[k]);  // x(k), before the plant moves with u(k)
  }
  CHECK(stats.controller_ticks == 11);
  CHECK(stats.integrator.steps == 0);  // no continuous states: no CVODE
  CHECK(stats.integrator.rhs_evals == 0);
}

TEST_CASE("an open-loop discrete plant: u(k) = r(k) with its Kronecker delta, feedthrough",
          "[simulator][discrete]") {
  // x(k+1) = 0.5 x(k) + u(k), y(k) = x(k) + 2 u(k), x(0) = 0, u(k) = 1 + 3 delta(k - 2):
  // x(k) = 2 (1 - 0.5^k) + 3 * 0.5^(k-3) from k = 3 on.
  StateSpacePlant plant = first_order(0.5, 1.0, 0.0, 2.0);
  const SignalPtr setpoint = sum_signal({step_signal(1.0, 0.0), impulse_signal(3.0, 0.2)});
  Simulator sim(plant, 0.1, 8);
  sim.set_reference(setpoint);
  sim.add_input_signal(0, setpoint);
  sim.set_output(0, nullptr);
  sim.set_command_input(0);
  MemoryLog log;
  sim.add_observer(log);
  sim.run();
  REQUIRE(log.t_s.size() == 8);
  for (int k = 0; k < 8; ++k) {
    INFO("k = " << k);
    const double u = k == 2 ? 4.0 : 1.0;
    const double x = 2.0 * (1.0 - std::pow(0.5, k)) + (k >= 3 ? 3.0 * std::pow(0.5, k - 3) : 0.0);
    CHECK(log.r[static_cast<std::size_t>(k)] == u);
    CHECK(log.u[static_cast<std::size_t>(k)] == u);
    CHECK(log.states[1][static_cast<std::size_t>(k)] == Approx(x).margin(1e-15));
    CHECK(log.y[static_cast<std::size_t>(k)] == Approx(x + 2.0 * u).margin(1e-15));
  }
}

TEST_CASE("a discrete plant takes its input at its ticks: a delayed command at the next one",
          "[simulator][discrete]") {
  // x(k+1) = x(k) + u(k), y = x. The counter commands c = 1, 2, 3, ... at t = 0, T, 2T, ...,
  // each written to the hold T/2 later, so the plant takes c(k-1) at tick k (0 at k = 0):
  // x(k) = 0 + 1 + ... + (k-1) = k (k - 1) / 2.
  StateSpacePlant plant = first_order(1.0, 1.0, 0.0);
  const double T = 1.0;
  const MemoryLog log = run_six_ticks(plant, T, task_at(T, std::make_unique<Counter>(), T / 2));
  REQUIRE(log.t_s.size() == 6);  // the delayed writes are events, not log points
  for (std::size_t k = 0; k < 6; ++k) {
    INFO("k = " << k);
    const double kk = static_cast<double>(k);
    CHECK(log.y[k] == kk * (kk - 1.0) / 2.0);
    CHECK(log.u[k] == kk);  // the hold at tick k: c(k-1)
  }
}

TEST_CASE("a discrete plant holds its output and state between its ticks",
          "[simulator][discrete]") {
  // x(k+1) = x(k) + u(k), y = x, under a counter at T/2: c = 1, 2, 3, ... at t = 0, T/2, T,
  // ... The plant takes the command of its tick, c = 2k + 1, so x(k) = k^2; the rows at
  // kT + T/2 (a controller tick between samples) show the held y(k) and sample index k.
  StateSpacePlant plant = first_order(1.0, 1.0, 0.0);
  const double T = 1.0;
  const MemoryLog log = run_six_ticks(plant, T, task_at(T / 2, std::make_unique<Counter>()));
  REQUIRE(log.t_s.size() == 11);  // t = 0, T/2, ..., 5 T
  for (std::size_t i = 0; i < 11; ++i) {
    INFO("t = " << log.t_s[i]);
    const double k = static_cast<double>(i / 2);
    CHECK(log.t_s[i] == 0.5 * static_cast<double>(i));
    CHECK(log.states[0][i] == k);
    CHECK(log.y[i] == k * k);
    CHECK(log.y_meas[i] == k * k);
    CHECK(log.u[i] == static_cast<double>(i + 1));  // the hold from t on
  }
}

TEST_CASE("a discrete plant's run refuses what its semantics cannot give",
          "[simulator][discrete]") {
  StateSpacePlant feedthrough = first_order(0.5, 1.0, 0.0, 1.0);
  Simulator sim(feedthrough, 0.1, 5);
  CHECK_THROWS_WITH(sim.add_control_task(task_at(0.1, std::make_unique<Proportional>(1.0))),
                    Catch::Contains("direct feedthrough"));
  CHECK_THROWS_WITH(sim.set_reference(impulse_signal(1.0, 0.25)),
                    Catch::Contains("not a sample time"));
  CHECK_THROWS_WITH(sim.add_input_signal(0, impulse_signal(1.0, 0.15)),
                    Catch::Contains("not a sample time"));
  StateSpacePlant plant = first_order(0.5, 1.0, 0.0);
  CHECK_THROWS_AS(Simulator(plant, 0.1, 0), InputError);
}
