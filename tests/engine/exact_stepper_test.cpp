// The exact path (ExactLinearStepper) against closed forms: a first-order lag under a held
// step and after an impulse, to 1e-12, which CVODE at its default tolerances would not
// reach; and when the simulator takes it, falls back to CVODE, or refuses solver.method
// exact.
#include <catch2/catch.hpp>
#include <cmath>

#include "cosim/core/error.hpp"
#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/models/converter.hpp"
#include "tests/engine/run_options.hpp"

using namespace cosim;

namespace {

constexpr double kTau = 0.1;  // s

// tau du/dt + u = v: the lag 1 / (tau s + 1) from v to u.
struct Lag {
  Plant plant;
  std::size_t v;
  Lag() {
    plant.add(std::make_unique<Converter>("converter", ConverterParameters{kTau, {}, {}}));
    v = plant.connect_input("v", "converter.v");
    plant.finalize();
  }
};

struct LagRun {
  MemoryLog log;
  RunStats stats;
};

LagRun run_lag(SignalPtr v, IntegratorOptions::Solver solver) {
  Lag lag;
  SimulationOptions options = test::run_options(1.0, 0.01);
  options.integrator.solver = solver;
  Simulator sim(lag.plant, {0.0}, options);
  sim.add_input_signal(lag.v, std::move(v));
  sim.set_output(*lag.plant.find_output("converter.u"), nullptr);
  LagRun r;
  sim.add_observer(r.log);
  r.stats = sim.run();
  return r;
}

}  // namespace

TEST_CASE("the exact path gives a lag's step response 1 - exp(-(t - t0)/tau) to 1e-12", "[exact]") {
  const double t0 = 0.35;  // s, between two log points' worth of offsets
  const LagRun r = run_lag(step_signal(1.0, t0), IntegratorOptions::Solver::automatic);
  REQUIRE(r.stats.solver.has_value());
  CHECK(r.stats.solver->exact);
  CHECK(r.stats.solver->reason == "linear plant, piecewise-constant inputs");
  // Two intervals, [0, t0] and [t0, 1]; the right-hand side at x = 0 at the start and at
  // the step's restart.
  CHECK(r.stats.integrator.steps == 2);
  CHECK(r.stats.integrator.reinits == 1);
  CHECK(r.stats.integrator.rhs_evals == 2);
  REQUIRE(r.log.t_s.size() == 101);
  for (std::size_t i = 0; i < r.log.t_s.size(); ++i) {
    const double t = r.log.t_s[i];
    const double expected = t < t0 ? 0.0 : 1.0 - std::exp(-(t - t0) / kTau);
    CHECK(r.log.y[i] == Approx(expected).margin(1e-12));
  }
}

TEST_CASE("an impulse on the exact path: u = area / tau exp(-(t - t0)/tau) to 1e-12", "[exact]") {
  const double area = 2.0;  // V s
  const double t0 = 0.2;    // s
  const LagRun r = run_lag(impulse_signal(area, t0), IntegratorOptions::Solver::exact);
  CHECK(r.stats.solver->exact);
  CHECK(r.stats.integrator.reinits == 1);  // the state jump
  for (std::size_t i = 0; i < r.log.t_s.size(); ++i) {
    const double t = r.log.t_s[i];
    const double expected = t < t0 - 1e-12 ? 0.0 : area / kTau * std::exp(-(t - t0) / kTau);
    CHECK(r.log.y[i] == Approx(expected).margin(1e-12));
  }
}

namespace {

constexpr double kBias = 0.4;  // V

// tau du/dt + u = v + bias: a linear component with a constant term (as a plug-in may
// have), which the exact path must carry in its forcing without a linear model of it.
class BiasedLag final : public Component {
 public:
  BiasedLag() : Component("lag") {}
  std::vector<std::string> state_names() const override { return {"u"}; }
  std::vector<std::string> input_names() const override { return {"v"}; }
  std::vector<std::string> output_names() const override { return {"u"}; }
  bool has_direct_feedthrough() const override { return false; }
  void outputs(double, std::span<const double> x, std::span<const double>,
               std::span<double> y) const override {
    y[0] = x[0];
  }
  void derivatives(double, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override {
    dxdt[0] = (u[0] + kBias - x[0]) / kTau;
  }
  LinearBlock linearization() const override {
    return {Eigen::MatrixXd::Constant(1, 1, -1.0 / kTau),
            Eigen::MatrixXd::Constant(1, 1, 1.0 / kTau), Eigen::MatrixXd::Identity(1, 1),
            Eigen::MatrixXd::Zero(1, 1)};
  }
  nlohmann::json parameters() const override { return {{"bias", kBias}}; }
};

}  // namespace

TEST_CASE("the exact path carries a linear plant's constant term: u = (v + bias)(1 - e^(-t/tau))",
          "[exact]") {
  Plant plant;
  plant.add(std::make_unique<BiasedLag>());
  const std::size_t v = plant.connect_input("v", "lag.v");
  plant.finalize();
  const double t0 = 0.35;  // s: the step in v
  Simulator sim(plant, {0.0}, test::run_options(1.0, 0.01));
  sim.add_input_signal(v, step_signal(1.0, t0));
  sim.set_output(*plant.find_output("lag.u"), nullptr);
  MemoryLog log;
  sim.add_observer(log);
  const RunStats stats = sim.run();
  CHECK(stats.solver->exact);
  REQUIRE(log.t_s.size() == 101);
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    const double t = log.t_s[i];
    // The bias from t = 0, then the step's own lag response from t0.
    const double expected =
        kBias * (1.0 - std::exp(-t / kTau)) + (t < t0 ? 0.0 : 1.0 - std::exp(-(t - t0) / kTau));
    CHECK(log.y[i] == Approx(expected).margin(1e-12));
  }
}

TEST_CASE("the exact path and CVODE give the same lag step response to CVODE's tolerance",
          "[exact]") {
  const LagRun exact = run_lag(step_signal(1.0, 0.35), IntegratorOptions::Solver::exact);
  const LagRun cvode = run_lag(step_signal(1.0, 0.35), IntegratorOptions::Solver::cvode);
  CHECK_FALSE(cvode.stats.solver->exact);
  CHECK(cvode.stats.solver->reason == "solver.method asks for CVODE");
  REQUIRE(exact.log.t_s == cvode.log.t_s);
  for (std::size_t i = 0; i < exact.log.t_s.size(); ++i) {
    // rtol 1e-8, atol 1e-10 on a signal of scale 1: the stable lag keeps the global
    // error within a few times the local one.
    CHECK(cvode.log.y[i] == Approx(exact.log.y[i]).margin(1e-7));
  }
}

TEST_CASE("a ramp or a sine on a plant input falls back to CVODE; solver exact refuses it",
          "[exact]") {
  for (const SignalPtr& v : {ramp_signal(1.0), sine_signal(1.0, 3.0)}) {
    const LagRun r = run_lag(v, IntegratorOptions::Solver::automatic);
    CHECK_FALSE(r.stats.solver->exact);
    CHECK(r.stats.solver->reason == "plant input 'v' has a signal that is not piecewise constant");
    CHECK(r.stats.integrator.rhs_evals > r.stats.integrator.steps);  // CVODE's counts
    CHECK_THROWS_WITH(run_lag(v, IntegratorOptions::Solver::exact),
                      "solver.method: exact does not apply: plant input 'v' has a signal "
                      "that is not piecewise constant");
  }
}

TEST_CASE("a plant with voltage limits falls back to CVODE: it is not linear", "[exact]") {
  Plant plant;
  plant.add(std::make_unique<Converter>("converter", ConverterParameters{kTau, -1.0, 1.0}));
  const std::size_t v = plant.connect_input("v", "converter.v");
  plant.finalize();
  Simulator sim(plant, {0.0}, test::run_options(1.0, 0.01));
  sim.add_input_signal(v, step_signal(0.5, 0.0));
  const SolverChoice choice = sim.stepper_choice();
  CHECK_FALSE(choice.exact);
  CHECK(choice.reason == "plant not linear: converter 'converter': voltage limits ignored");
}
