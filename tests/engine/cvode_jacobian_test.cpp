// CVODE on a linear plant takes the plant's A as its Jacobian (no difference quotients);
// a plant that is only linear in a region keeps the difference quotients. The two give
// the same trace, to CVODE's tolerance.
#include <catch2/catch.hpp>
#include <cmath>

#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/models/converter.hpp"
#include "tests/engine/run_options.hpp"

using namespace cosim;

namespace {

struct LagRun {
  MemoryLog log;
  RunStats stats;
};

// tau du/dt + u = v under a 1 V step, on CVODE; limits far outside the run's range of v
// make the converter nonlinear in name only (it reports a linearization note).
LagRun run_lag(std::optional<double> v_limit_V) {
  Plant plant;
  const ConverterParameters p{0.1, v_limit_V ? std::optional(-*v_limit_V) : std::nullopt,
                              v_limit_V};
  plant.add(std::make_unique<Converter>("converter", p));
  const std::size_t v = plant.connect_input("v", "converter.v");
  plant.finalize();
  SimulationOptions options = test::run_options(1.0, 0.01);
  options.integrator.solver = IntegratorOptions::Solver::cvode;
  Simulator sim(plant, {0.0}, options);
  sim.add_input_signal(v, step_signal(1.0, 0.0));
  sim.set_output(*plant.find_output("converter.u"), nullptr);
  LagRun r;
  sim.add_observer(r.log);
  r.stats = sim.run();
  return r;
}

}  // namespace

TEST_CASE("CVODE on a linear plant uses its A as the Jacobian, not difference quotients",
          "[cvode][jacobian]") {
  const LagRun analytic = run_lag(std::nullopt);
  const LagRun quotients = run_lag(100.0);
  CHECK(analytic.stats.integrator.lin_rhs_evals == 0);
  CHECK(quotients.stats.integrator.lin_rhs_evals > 0);
  REQUIRE(analytic.log.t_s == quotients.log.t_s);
  for (std::size_t i = 0; i < analytic.log.t_s.size(); ++i) {
    const double closed_form = 1.0 - std::exp(-analytic.log.t_s[i] / 0.1);
    // rtol 1e-8 and atol 1e-10 on a signal of scale 1 (as the simulator's own lag test).
    CHECK(analytic.log.y[i] == Approx(closed_form).margin(1e-7));
    CHECK(analytic.log.y[i] == Approx(quotients.log.y[i]).margin(1e-7));
  }
}
