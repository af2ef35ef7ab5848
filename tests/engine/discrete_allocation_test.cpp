// A discrete plant's run allocates nothing per sample: the allocations of Simulator::run()
// do not grow with the number of samples. This file replaces the global operator new of
// the engine test runner to count them (tests/allocation_count.hpp; the plants' Eigen
// products write into buffers sized on construction).
#include <catch2/catch.hpp>

#include "cosim/engine/discrete_plant.hpp"
#include "cosim/engine/simulator.hpp"
#include "tests/allocation_count.hpp"

using namespace cosim;

namespace {

// u = r - y.
class UnityError final : public DiscreteController {
 public:
  std::size_t measurement_count() const override { return 1; }
  double update(double r, std::span<const double> y) override { return r - y[0]; }
  nlohmann::json describe() const override { return nlohmann::json::object(); }
};

class RowCount final : public Observer {
 public:
  void begin(const std::vector<std::string>&) override {}
  void record(const TraceRow&) override { ++rows; }
  long rows = 0;
};

// The allocations of one run of `samples` samples: a stable second-order difference
// equation under u = r - y, or its open loop driven by a set-point with an impulse.
long allocations_of_run(std::int64_t samples, bool closed_loop) {
  Eigen::VectorXd y(3), u(3);
  y << 1.0, -0.5, 0.06;
  u << 0.0, 1.0, 0.5;
  DifferenceEquationPlant plant(y, u, {}, {}, {});
  Simulator sim(plant, 0.1, samples);
  const SignalPtr setpoint = sum_signal({step_signal(1.0, 0.0), impulse_signal(2.0, 0.3)});
  sim.set_reference(setpoint);
  sim.set_output(0, nullptr);
  sim.set_command_input(0);
  if (closed_loop) {
    sim.add_control_task({PeriodicTask(seconds_to_simtime(0.1), 0),
                          0,
                          std::make_unique<UnityError>(),
                          {Sampler(Sampler::Source::output, 0)},
                          0});
  } else {
    sim.add_input_signal(0, setpoint);
  }
  RowCount rows;
  sim.add_observer(rows);
  const long before = test::allocation_count();
  sim.run();
  const long during = test::allocation_count() - before;
  REQUIRE(rows.rows == samples);
  return during;
}

}  // namespace

TEST_CASE("a discrete plant's run allocates nothing per sample", "[simulator][discrete]") {
  for (const bool closed_loop : {false, true}) {
    INFO((closed_loop ? "closed loop" : "open loop"));
    CHECK(allocations_of_run(10, closed_loop) == allocations_of_run(10'000, closed_loop));
  }
}
