// The first-order and triangle holds (lti/sample_hold.hpp) on the antenna under a
// proportional angle loop, run by CVODE, against the exact recursion over each period
// written in this test: u = a + b (t - t_k) / T moves x by Phi x + G2 a + G3 b, with Phi,
// G2, G3 from Eigen's matrix exponential of [[A T, B T, 0], [0, 0, 1], [0, 0, 0]]; and the
// sampled models the loop analysis takes, against that recursion and (the triangle hold)
// against the triangle-hold discretization c2d foh delayed by one period.
#include <catch2/catch.hpp>
#include <unsupported/Eigen/MatrixFunctions>

#include "cosim/core/error.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/lti/discretize.hpp"
#include "cosim/lti/minimal_realization.hpp"
#include "cosim/lti/sample_hold.hpp"
#include "cosim/models/antenna_plant.hpp"
#include "tests/engine/run_options.hpp"

using namespace cosim;

namespace {

constexpr double T = 0.05;  // s
constexpr double kp = 4.0;  // V/rad
constexpr int ticks = 80;   // 4 s

// u = kp (r - theta).
class Proportional final : public DiscreteController {
 public:
  std::size_t measurement_count() const override { return 1; }
  double update(double reference, std::span<const double> m) override {
    return kp * (reference - m[0]);
  }
  nlohmann::json describe() const override { return nlohmann::json::object(); }
};

// The antenna: theta' = w, w' = -12.24 w + 0.2 c, c' = -10 c + 10 v.
Eigen::Matrix3d antenna_A() {
  Eigen::Matrix3d A;
  A << 0, 1, 0, 0, -12.24, 0.2, 0, 0, -10;
  return A;
}
Eigen::Vector3d antenna_B() { return {0, 0, 10}; }

struct Ramps {
  Eigen::Matrix3d Phi;
  Eigen::Vector3d G2, G3;
};

Ramps ramps() {
  Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
  M.block<3, 3>(0, 0) = antenna_A() * T;
  M.block<3, 1>(0, 3) = antenna_B() * T;
  M(3, 4) = 1.0;
  const Eigen::Matrix<double, 5, 5> E = M.exp();
  return {E.block<3, 3>(0, 0), E.block<3, 1>(0, 3), E.block<3, 1>(0, 4)};
}

// The ramp the hold puts out over [t_k, t_k + T): start a, rise b.
std::pair<double, double> ramp(HoldKind kind, double c, double c_before) {
  if (kind == HoldKind::triangle) return {c_before, c - c_before};
  return {c, c - c_before};  // first order
}

struct HeldRun {
  MemoryLog log;
  std::size_t theta;  // its column
};

HeldRun run_with(HoldKind kind) {
  Plant plant;
  assemble_antenna_plant(plant);
  SimulationOptions options = test::run_options(ticks * T, T / 2.0);
  options.integrator.rtol = 1e-11;
  options.integrator.atol = 1e-13;
  Simulator sim(plant, {0.0, 0.0, 0.0}, options);
  sim.set_reference(step_signal(1.0, 0.0));
  sim.set_output(*plant.find_output("rotor.theta"), nullptr);
  const std::size_t v = *plant.find_input("v");
  sim.set_command_input(v);
  const std::size_t task =
      sim.add_control_task({PeriodicTask(seconds_to_simtime(T), 0),
                            0,
                            std::make_unique<Proportional>(),
                            {Sampler(Sampler::Source::state, *plant.find_state("rotor.theta"))},
                            v});
  sim.set_task_hold(task, kind);
  CHECK(!sim.stepper_choice().exact);  // the input ramps: CVODE
  HeldRun r{MemoryLog(), *plant.find_state("rotor.theta")};
  sim.add_observer(r.log);
  sim.run();
  return r;
}

}  // namespace

TEST_CASE("a first-order or triangle hold drives the plant as the exact ramp recursion says",
          "[simulator][hold]") {
  const Ramps r = ramps();
  for (const HoldKind kind : {HoldKind::first_order, HoldKind::triangle}) {
    INFO("hold " << hold_name(kind));
    const HeldRun run = run_with(kind);
    const MemoryLog& log = run.log;
    REQUIRE(log.t_s.size() == 2 * ticks + 1);  // every T / 2
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    double c_before = 0.0;
    for (int k = 0; k < ticks; ++k) {
      const auto row = static_cast<std::size_t>(2 * k);
      INFO("tick " << k);
      // 1e-9 of the angle's scale (1 rad), 1e-9 of the command's (kp V): CVODE at rtol
      // 1e-11 against the exact recursion.
      CHECK(log.states[run.theta][row] == Approx(x(0)).margin(1e-9));
      const double c = kp * (1.0 - x(0));
      const auto [a, b] = ramp(kind, c, c_before);
      CHECK(log.u[row] == Approx(a).margin(1e-9 * kp));                // at the tick
      CHECK(log.u[row + 1] == Approx(a + b / 2.0).margin(1e-9 * kp));  // half a period on
      x = r.Phi * x + r.G2 * a + r.G3 * b;
      c_before = c;
    }
  }
}

TEST_CASE("the sampled model through a first-order or triangle hold is the ramp recursion",
          "[lti][hold]") {
  const StateSpace plant{antenna_A(), antenna_B(), Eigen::RowVector3d(1, 0, 0),
                         Eigen::MatrixXd::Zero(1, 1), 0.0};
  const Ramps r = ramps();
  for (const HoldKind kind : {HoldKind::first_order, HoldKind::triangle}) {
    INFO("hold " << hold_name(kind));
    const StateSpace d = sampled_through_hold(plant, T, kind);
    REQUIRE(d.states() == 4);  // [x; c(k-1)]
    // An arbitrary command sequence through both.
    Eigen::Vector4d z = Eigen::Vector4d::Zero();
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    double c_before = 0.0;
    for (int k = 0; k < 20; ++k) {
      const double c = std::sin(0.7 * k) + 0.3 * k;
      z = d.A * z + d.B * c;
      const auto [a, b] = ramp(kind, c, c_before);
      x = r.Phi * x + r.G2 * a + r.G3 * b;
      c_before = c;
      CHECK((z.head<3>() - x).norm() <= 1e-12 * (1.0 + x.norm()));
      CHECK(z(3) == c);
    }
  }
  // The delayed triangle hold is the triangle hold (c2d foh) one period late:
  // P_triangle(z) = P_foh(z) / z.
  const TransferFunction triangle =
      minimal_transfer_function(sampled_through_hold(plant, T, HoldKind::triangle));
  const TransferFunction foh = minimal_transfer_function(c2d(plant, T, DiscretizationMethod::foh));
  for (const std::complex<double> z : {std::complex<double>(0.3, 0.8), {1.7, -0.2}, {-0.9, 0.1}}) {
    const std::complex<double> expected = evaluate(foh, z) / z;
    CHECK(std::abs(evaluate(triangle, z) - expected) <= 1e-9 * std::abs(expected));
  }
}

TEST_CASE("ramped holds are refused where they cannot be", "[simulator][hold]") {
  const StateSpace with_feedthrough{antenna_A(), antenna_B(), Eigen::RowVector3d(1, 0, 0),
                                    Eigen::MatrixXd::Ones(1, 1), 0.0};
  CHECK_THROWS_WITH(sampled_through_hold(with_feedthrough, T, HoldKind::first_order),
                    Catch::Contains("feedthrough"));
  CHECK_NOTHROW(sampled_through_hold(with_feedthrough, T, HoldKind::triangle));
  Plant plant;
  assemble_antenna_plant(plant);
  SimulationOptions options = test::run_options(1.0, T);
  options.integrator.solver = IntegratorOptions::Solver::exact;
  Simulator sim(plant, {0.0, 0.0, 0.0}, options);
  const std::size_t v = *plant.find_input("v");
  const std::size_t task = sim.add_control_task({PeriodicTask(seconds_to_simtime(T), 0),
                                                 0,
                                                 std::make_unique<Proportional>(),
                                                 {Sampler(Sampler::Source::state, 0)},
                                                 v});
  sim.set_task_hold(task, HoldKind::triangle);
  CHECK_THROWS_WITH(
      sim.stepper_choice(),
      Catch::Contains("exact does not apply: a controller's hold ramps its input between ticks"));
}
