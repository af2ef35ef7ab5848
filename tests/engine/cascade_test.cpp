// A cascade in the engine: an outer task whose command is an inner task's reference
// (Simulator::set_task_reference), at two rates, against the exact discrete recursion
// x(k+1) = Ad x(k) + Bd u(k) of the antenna with Ad, Bd from the matrix exponential of
// [[A, B], [0, 0]] T (Eigen's expm, not CVODE), the two laws written out in the test.
#include <catch2/catch.hpp>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "cosim/core/error.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/models/antenna_plant.hpp"
#include "tests/engine/run_options.hpp"

using namespace cosim;

namespace {

// u = gain (r - m) on one measurement.
class Proportional final : public DiscreteController {
 public:
  explicit Proportional(double gain) : gain_(gain) {}
  std::size_t measurement_count() const override { return 1; }
  double update(double reference, std::span<const double> m) override {
    return gain_ * (reference - m[0]);
  }
  nlohmann::json describe() const override { return nlohmann::json::object(); }

 private:
  double gain_;
};

// Inner speed loop u = kw (w_ref - w) every T, outer position loop w_ref = kt (r - theta)
// every 5 T. Speed loop: (s + 12.24)(s + 10) + 2 kw = s^2 + 22.24 s + 122.4 + 2 kw, damping
// 0.7 at kw = 65 (wn = 15.9 rad/s, DC gain 130 / 252 = 0.52); the position loop closes
// around that gain and the integrator theta' = w at 0.52 kt = 1.55 rad/s, a decade slower.
constexpr double kw = 65.0;
constexpr double kt = 3.0;
constexpr double T = 0.01;
constexpr int outer_every = 5;

}  // namespace

TEST_CASE("an outer task's command is the inner task's reference, as the exact recursion says",
          "[simulator][cascade]") {
  Plant plant;
  assemble_antenna_plant(plant);
  const std::size_t theta = *plant.find_state("rotor.theta");
  const std::size_t w = *plant.find_state("rotor.w");
  const std::size_t v = *plant.find_input("v");
  // 6 s: nine time constants of the position loop (1 / 1.55 rad/s).
  Simulator sim(plant, {0.0, 0.0, 0.0}, test::run_options(6.0, T));
  sim.set_reference(step_signal(1.0, 0.0));
  sim.set_output(*plant.find_output("rotor.theta"), nullptr);
  sim.set_command_input(v);
  // The outer task first: at the instants both are due it writes the reference the
  // inner one reads.
  const std::size_t outer =
      sim.add_control_task({PeriodicTask(seconds_to_simtime(outer_every * T), 0),
                            0,
                            std::make_unique<Proportional>(kt),
                            {Sampler(Sampler::Source::state, theta)},
                            std::nullopt});
  const std::size_t inner = sim.add_control_task({PeriodicTask(seconds_to_simtime(T), 0),
                                                  0,
                                                  std::make_unique<Proportional>(kw),
                                                  {Sampler(Sampler::Source::state, w)},
                                                  v});
  sim.set_task_reference(inner, outer);
  sim.add_command_columns({"u.position", "u.speed"});
  MemoryLog log;
  sim.add_observer(log);
  sim.run();
  REQUIRE(log.state_names.size() == 5);
  CHECK(log.state_names[3] == "u.position");
  CHECK(log.state_names[4] == "u.speed");

  // Independent route: Ad, Bd from expm([[A, B], [0, 0]] T), states [theta, w, u].
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.block<3, 3>(0, 0) << 0, 1, 0, 0, -12.24, 0.2, 0, 0, -10;
  M.block<3, 1>(0, 3) << 0, 0, 10;
  const Eigen::Matrix4d E = (M * T).exp();
  const Eigen::Matrix3d Ad = E.block<3, 3>(0, 0);
  const Eigen::Vector3d Bd = E.block<3, 1>(0, 3);

  REQUIRE(log.t_s.size() == 601);  // a row at every inner tick
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double w_ref = 0.0;
  for (std::size_t k = 0; k < log.t_s.size(); ++k) {
    INFO("tick " << k << ", t = " << log.t_s[k] << " s");
    if (k % outer_every == 0) w_ref = kt * (1.0 - x(0));
    const double u = kw * (w_ref - x(1));
    // 1e-6 of each signal's scale (theta -> 1, w_ref <= kt, u <= kw kt): CVODE at rtol
    // 1e-8 against exact matrix exponentials.
    CHECK(log.states[theta][k] == Approx(x(0)).margin(1e-6));
    CHECK(log.states[w][k] == Approx(x(1)).margin(1e-6 * kt));
    CHECK(log.states[3][k] == Approx(w_ref).margin(1e-6 * kt));
    CHECK(log.states[4][k] == Approx(u).margin(1e-6 * kw * kt));
    CHECK(log.u[k] == log.states[4][k]);  // the trace's u is the held plant command
    x = Ad * x + Bd * u;
  }
  CHECK(x(0) == Approx(1.0).margin(1e-3));  // the position loop settles on the set-point
}

TEST_CASE("a task's reference must come from a task added before it", "[simulator][cascade]") {
  Plant plant;
  assemble_antenna_plant(plant);
  Simulator sim(plant, {0.0, 0.0, 0.0}, test::run_options(1.0, T));
  const std::size_t a = sim.add_control_task({PeriodicTask(seconds_to_simtime(T), 0),
                                              0,
                                              std::make_unique<Proportional>(1.0),
                                              {Sampler(Sampler::Source::state, 0)},
                                              std::nullopt});
  const std::size_t b = sim.add_control_task({PeriodicTask(seconds_to_simtime(T), 0),
                                              0,
                                              std::make_unique<Proportional>(1.0),
                                              {Sampler(Sampler::Source::state, 1)},
                                              std::nullopt});
  CHECK_THROWS_AS(sim.set_task_reference(a, b), InputError);
  CHECK_THROWS_AS(sim.set_task_reference(a, a), InputError);
  CHECK_THROWS_AS(sim.set_task_reference(2, a), InputError);
  CHECK_NOTHROW(sim.set_task_reference(b, a));
  CHECK_THROWS_AS(sim.add_command_columns({"u.a"}), InputError);
}
