// The hybrid loop against independent numbers: closed-form continuous responses, and
// the exact discrete recursion x(k+1) = Ad x(k) + Bd u(k) with Ad, Bd from the matrix
// exponential of the augmented matrix [[A, B], [0, 0]] T (Eigen's expm, not CVODE).
#include "cosim/engine/simulator.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "cosim/controllers/state_feedback.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/step_metrics.hpp"
#include "cosim/models/antenna_plant.hpp"
#include "cosim/models/converter.hpp"
#include "tests/engine/run_options.hpp"

using namespace cosim;

namespace {

// Converts the plant's state order to the seed's [theta, w, u].
std::vector<std::size_t> seed_state_order(const Plant& plant) {
  return {*plant.find_state("rotor.theta"), *plant.find_state("rotor.w"),
          *plant.find_state("converter.u")};
}

}  // namespace

TEST_CASE("converter step follows 1 - exp(-t/tau)", "[simulator]") {
  Plant plant;
  plant.add(std::make_unique<Converter>("converter", ConverterParameters{0.1, {}, {}}));
  const auto v = plant.connect_input("v", "converter.v");
  plant.finalize();
  Simulator sim(plant, {0.0}, test::run_options(1.0, 0.01));
  sim.add_input_signal(v, step_signal(1.0, 0.0));
  sim.set_output(*plant.find_output("converter.u"), nullptr);
  MemoryLog log;
  sim.add_observer(log);
  sim.run();
  REQUIRE(log.t_s.size() == 101);
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    // 1e-7: rtol 1e-8 and atol 1e-10 bound the local error; the global error of this
    // stable lag stays within a few times that.
    CHECK(log.y[i] == Approx(1.0 - std::exp(-log.t_s[i] / 0.1)).margin(1e-7));
  }
}

TEST_CASE("antenna open loop follows the closed form of 2 / (s^2 (s+10) (s+12.24))",
          "[simulator][antenna]") {
  Plant plant;
  assemble_antenna_plant(plant);
  Simulator sim(plant, {0.0, 0.0, 0.0}, test::run_options(3.0, 0.01));
  sim.add_input_signal(*plant.find_input("v"), step_signal(1.0, 0.0));
  sim.set_output(*plant.find_output("rotor.theta"), nullptr);
  MemoryLog log;
  sim.add_observer(log);
  sim.run();
  // Partial fractions of 2 / (s^2 (s + a) (s + b)), a = 10, b = 12.24.
  const double a = 10.0, b = 12.24;
  const auto theta = [&](double t) {
    return 2.0 * (t / (a * b) - (a + b) / (a * a * b * b) + std::exp(-a * t) / (a * a * (b - a)) +
                  std::exp(-b * t) / (b * b * (a - b)));
  };
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    // 1e-6 absolute on theta of up to 0.05 rad: the tolerance the issue asks for, well
    // above the solver's error at rtol 1e-8.
    CHECK(log.y[i] == Approx(theta(log.t_s[i])).margin(1e-6));
  }
}

TEST_CASE("the antenna hybrid loop equals the exact discrete recursion at every sample",
          "[simulator][antenna]") {
  Plant plant;
  assemble_antenna_plant(plant);
  const auto order = seed_state_order(plant);
  const double T = 0.1;
  const Eigen::RowVector3d K(171.6021, 15.1769, 0.1630);
  const double kr = 171.6021;

  Simulator sim(plant, {0.0, 0.0, 0.0}, test::run_options(5.0, 0.01));
  sim.set_reference(step_signal(1.0, 0.0));
  sim.set_output(*plant.find_output("rotor.theta"), nullptr);
  sim.set_command_input(*plant.find_input("v"));
  ControlTask task{PeriodicTask(seconds_to_simtime(T), 0),
                   0,
                   std::make_unique<StateFeedback>(K, kr),
                   {},
                   *plant.find_input("v")};
  for (const std::size_t s : order) task.samplers.emplace_back(Sampler::Source::state, s);
  sim.add_control_task(std::move(task));
  MemoryLog log;
  sim.add_observer(log);
  const RunStats stats = sim.run();
  CHECK(stats.controller_ticks == 51);

  // Independent route: Ad, Bd from expm([[A, B], [0, 0]] T).
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.block<3, 3>(0, 0) << 0, 1, 0, 0, -12.24, 0.2, 0, 0, -10;
  M.block<3, 1>(0, 3) << 0, 0, 10;
  const Eigen::Matrix4d E = (M * T).exp();
  const Eigen::Matrix3d Ad = E.block<3, 3>(0, 0);
  const Eigen::Vector3d Bd = E.block<3, 1>(0, 3);

  std::vector<Eigen::Vector3d> x_exact{Eigen::Vector3d::Zero()};
  std::vector<double> u_exact;
  Eigen::Vector3d scale = Eigen::Vector3d::Zero();  // max |x_j| over the run
  for (int i = 0; i <= 50; ++i) {
    u_exact.push_back(-K.dot(x_exact.back()) + kr * 1.0);
    scale = scale.cwiseMax(x_exact.back().cwiseAbs());
    x_exact.push_back(Ad * x_exact.back() + Bd * u_exact.back());
  }

  std::size_t k = 0;
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    if (std::abs(log.t_s[i] - static_cast<double>(k) * T) > 1e-12) continue;
    // 1e-6 relative to each signal's scale over the run (late samples are small
    // differences of large terms): CVODE at rtol 1e-8 against exact matrix exponentials.
    CHECK(log.u[i] == Approx(u_exact[k]).margin(1e-6 * kr));
    for (int j = 0; j < 3; ++j) {
      CHECK(log.states[order[static_cast<std::size_t>(j)]][i] ==
            Approx(x_exact[k][j]).margin(1e-6 * scale[j]));
    }
    ++k;
  }
  CHECK(k == 51);

  // Settling time (5%) from the seed: 0.99 s, within 1%.
  const StepMetrics m = compute_step_metrics(log.t_s, log.r, log.y, log.u);
  CHECK(m.settling_time_5 == Approx(0.99).epsilon(0.01));
}
