// Timing semantics of the loop (docs/timing.md): ticks at exactly offset + k * period, a
// tick at t = 0, none missed or doubled, the integrator never past a pending tick, and
// CVODE re-initialised exactly when a held value changes.
#include <catch2/catch.hpp>
#include <cmath>

#include "cosim/core/error.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/simulator.hpp"
#include "tests/engine/run_options.hpp"

using namespace cosim;

namespace {

// dx/dt = -x + u; records the latest time the right-hand side was asked about.
class ProbeLag final : public Component {
 public:
  ProbeLag() : Component("probe") {}
  std::vector<std::string> state_names() const override { return {"x"}; }
  std::vector<std::string> input_names() const override { return {"u"}; }
  std::vector<std::string> output_names() const override { return {"x"}; }
  bool has_direct_feedthrough() const override { return false; }
  void outputs(double, std::span<const double> x, std::span<const double>,
               std::span<double> y) const override {
    y[0] = x[0];
  }
  void derivatives(double t_s, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override {
    latest_rhs_time_s = std::max(latest_rhs_time_s, t_s);
    dxdt[0] = -x[0] + u[0];
  }
  LinearBlock linearization() const override {
    return {Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Ones(1, 1),
            Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1)};
  }
  nlohmann::json parameters() const override { return nlohmann::json::object(); }
  mutable double latest_rhs_time_s = 0.0;
};

// Reads the time from a set-point r(t) = t and checks each tick against k * period.
class TickChecker final : public DiscreteController {
 public:
  TickChecker(double period_s, const ProbeLag& probe, std::vector<double> commands)
      : period_s_(period_s), probe_(probe), commands_(std::move(commands)) {}
  std::size_t measurement_count() const override { return 0; }
  double update(double t_s, std::span<const double>) override {
    const double expected = static_cast<double>(ticks) * period_s_;
    // r(t) = t at t = k * period computed from integer nanoseconds: exact to rounding.
    if (std::abs(t_s - expected) > 1e-9 * std::max(1.0, expected)) ++misplaced;
    if (probe_.latest_rhs_time_s > t_s + 1e-12) ++integrator_past_tick;
    const double u =
        commands_.empty() ? 0.0 : commands_[static_cast<std::size_t>(ticks) % commands_.size()];
    ++ticks;
    return u;
  }
  nlohmann::json describe() const override { return nlohmann::json::object(); }

  long ticks = 0;
  long misplaced = 0;
  long integrator_past_tick = 0;

 private:
  double period_s_;
  const ProbeLag& probe_;
  std::vector<double> commands_;
};

struct Loop {
  Plant plant;
  ProbeLag* probe;
  Loop() {
    probe = dynamic_cast<ProbeLag*>(&plant.add(std::make_unique<ProbeLag>()));
    plant.connect_input("u", "probe.u");
    plant.finalize();
  }
};

}  // namespace

TEST_CASE("10^6 ticks at 1e-4 s: each at k * period, none missed or doubled, none overrun",
          "[timing]") {
  Loop loop;
  const double period_s = 1e-4;
  constexpr long n_ticks = 1'000'000;
  SimulationOptions o;
  o.duration = seconds_to_simtime(period_s * (n_ticks - 1));
  o.log_period = o.duration;
  Simulator sim(loop.plant, {1.0}, o);
  sim.set_reference(ramp_signal(1.0));  // r(t) = t
  auto checker = std::make_unique<TickChecker>(period_s, *loop.probe, std::vector<double>{});
  TickChecker& c = *checker;
  sim.add_control_task(
      {PeriodicTask(seconds_to_simtime(period_s), 0), 0, std::move(checker), {}, 0});
  const RunStats stats = sim.run();
  CHECK(c.ticks == n_ticks);  // ticks at 0, T, ..., (n - 1) T: the last one at the end time
  CHECK(stats.controller_ticks == n_ticks);
  CHECK(c.misplaced == 0);
  CHECK(c.integrator_past_tick == 0);
  CHECK(stats.integrator.reinits == 0);  // the command never changed
}

TEST_CASE("ticks with an offset start at the offset; log points include every tick", "[timing]") {
  Loop loop;
  Simulator sim(loop.plant, {0.0}, test::run_options(1.0, 0.25));
  sim.set_reference(ramp_signal(1.0));
  auto checker = std::make_unique<TickChecker>(0.3, *loop.probe, std::vector<double>{});
  sim.add_control_task({PeriodicTask(seconds_to_simtime(0.3), seconds_to_simtime(0.1)),
                        0,
                        std::move(checker),
                        {},
                        0});
  MemoryLog log;
  sim.add_observer(log);
  sim.run();
  // Log period points 0, .25, .5, .75, 1 and ticks .1, .4, .7, 1.0 (shared with the end).
  const std::vector<double> expected{0.0, 0.1, 0.25, 0.4, 0.5, 0.7, 0.75, 1.0};
  REQUIRE(log.t_s.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) CHECK(log.t_s[i] == Approx(expected[i]));
}

TEST_CASE("CVODE is re-initialised once per change of a held value after t = 0", "[timing]") {
  Loop loop;
  Simulator sim(loop.plant, {0.0}, test::run_options(2.0, 0.5));
  // Commands repeat with period 8 ticks: 1,1,1,2,2,0,0,0 -> at ticks 0..20 the value
  // changes at k = 0 (0 -> 1, before the first step: no reinit), 3, 5, 8, 11, 13, 16, 19.
  const std::vector<double> commands{1, 1, 1, 2, 2, 0, 0, 0};
  auto checker = std::make_unique<TickChecker>(0.1, *loop.probe, commands);
  sim.add_control_task({PeriodicTask(seconds_to_simtime(0.1), 0), 0, std::move(checker), {}, 0});
  sim.set_command_input(0);
  MemoryLog log;
  sim.add_observer(log);
  const RunStats stats = sim.run();
  long changes_after_start = 0;
  for (std::size_t i = 1; i < log.u.size(); ++i) changes_after_start += log.u[i] != log.u[i - 1];
  CHECK(changes_after_start == 7);
  CHECK(stats.integrator.reinits == changes_after_start);
}

TEST_CASE("a jump of an input signal re-initialises; a kink only stops there", "[timing]") {
  Loop loop;
  Simulator sim(loop.plant, {0.0}, test::run_options(3.0, 1.0));
  sim.add_input_signal(0, step_signal(1.0, 0.75));
  sim.add_input_signal(0, ramp_signal(1.0, 1.5));
  sim.set_output(0, nullptr);
  MemoryLog log;
  sim.add_observer(log);
  const RunStats stats = sim.run();
  CHECK(stats.integrator.reinits == 1);
  // x(t) for dx/dt = -x + u, u = H(t - .75) + (t - 1.5) H(t - 1.5), x(0) = 0.
  const auto x = [](double t) {
    double v = 0.0;
    if (t > 0.75) v += 1.0 - std::exp(-(t - 0.75));
    if (t > 1.5) v += (t - 1.5) - 1.0 + std::exp(-(t - 1.5));
    return v;
  };
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    CHECK(log.y[i] == Approx(x(log.t_s[i])).margin(1e-7));  // rtol 1e-8: see the step test
  }
}

TEST_CASE("a computation delay writes the hold at t + delay", "[timing]") {
  Loop loop;
  Simulator sim(loop.plant, {0.0}, test::run_options(0.5, 0.05));
  auto checker = std::make_unique<TickChecker>(0.2, *loop.probe, std::vector<double>{1.0});
  sim.add_control_task({PeriodicTask(seconds_to_simtime(0.2), 0),
                        seconds_to_simtime(0.05),
                        std::move(checker),
                        {},
                        0});
  sim.set_command_input(0);
  MemoryLog log;
  sim.add_observer(log);
  sim.run();
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    CHECK(log.u[i] == (log.t_s[i] >= 0.05 - 1e-12 ? 1.0 : 0.0));
  }
  CHECK_THROWS_AS(
      sim.add_control_task({PeriodicTask(100, 0),
                            100,
                            std::make_unique<TickChecker>(0.1, *loop.probe, std::vector<double>{}),
                            {},
                            0}),
      InputError);
}
