// Per-task sensing (docs/timing.md): each control task reads the sensor through its own
// measurement path at its own ticks, so a second task or another log period does not
// change one draw of what the first task samples. The reference is the first task's run
// alone: the same task must see the same numbers, to the last bit, in the other runs.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "cosim/engine/memory_log.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/models/converter.hpp"
#include "cosim/models/sensor.hpp"
#include "tests/engine/run_options.hpp"

using namespace cosim;

namespace {

// u = gain (r - m), keeping every measurement it is handed.
class RecordingProportional final : public DiscreteController {
 public:
  RecordingProportional(double gain, std::vector<double>& seen) : gain_(gain), seen_(seen) {}
  std::size_t measurement_count() const override { return 1; }
  double update(double reference, std::span<const double> m) override {
    seen_.push_back(m[0]);
    return gain_ * (reference - m[0]);
  }
  nlohmann::json describe() const override { return nlohmann::json::object(); }

 private:
  double gain_;
  std::vector<double>& seen_;
};

struct Sampled {
  std::vector<double> first;   // what the first task read at its ticks
  std::vector<double> second;  // what the second task read, when there is one
  MemoryLog log;
};

// Two independent lags c1 (driven by v1, measured through the sensor) and c2 (v2): the
// second task drives v2 only, so the plant the first task sees is the same in every run.
Sampled run(double log_period_s, bool second_task) {
  Plant plant;
  plant.add(std::make_unique<Converter>("c1", ConverterParameters{0.1, {}, {}}));
  plant.add(std::make_unique<Converter>("c2", ConverterParameters{0.05, {}, {}}));
  const std::size_t v1 = plant.connect_input("v1", "c1.v");
  const std::size_t v2 = plant.connect_input("v2", "c2.v");
  plant.finalize();
  Sensor sensor(SensorParameters{nullptr, 0.05, 7, 1e-3});
  Simulator sim(plant, {0.0, 0.0}, test::run_options(0.5, log_period_s));
  sim.set_reference(step_signal(1.0, 0.0));
  sim.set_output(*plant.find_output("c1.u"), &sensor);
  sim.set_command_input(v1);
  Sampled s;
  const Sampler measured(Sampler::Source::measured_output, 0);
  sim.add_control_task({PeriodicTask(seconds_to_simtime(0.01), 0),
                        0,
                        std::make_unique<RecordingProportional>(2.0, s.first),
                        {measured},
                        v1});
  if (second_task) {
    // Faster, offset, and due at some of the first task's ticks too (t = 0.03, 0.06, ...).
    sim.add_control_task({PeriodicTask(seconds_to_simtime(0.003), 0),
                          0,
                          std::make_unique<RecordingProportional>(1.0, s.second),
                          {measured},
                          v2});
  }
  sim.add_observer(s.log);
  sim.run();
  return s;
}

}  // namespace

TEST_CASE("a second task or another log period does not change what the first task samples",
          "[simulator][sensor]") {
  const Sampled alone = run(0.01, false);
  REQUIRE(alone.first.size() == 51);
  const Sampled with_second = run(0.01, true);
  const Sampled fine_log = run(0.0007, false);
  // Bit for bit: the same draws at the same ticks.
  CHECK(with_second.first == alone.first);
  CHECK(fine_log.first == alone.first);
  // The second task reads noise of its own: at a common tick (t = 0.03 s, the first task's
  // tick 3 and the second's tick 10) the two readings of the same plant output differ.
  REQUIRE(with_second.second.size() == 167);
  CHECK(with_second.second[10] != alone.first[3]);
  // The readings are noisy: the sensor's step is 1e-3 and its noise std 0.05, so the
  // measurement of y(0) = 0 is not 0 but a multiple of the step.
  CHECK(alone.first[0] != 0.0);
  CHECK(std::abs(alone.first[0] / 1e-3 - std::round(alone.first[0] / 1e-3)) < 1e-9);
  // The trace's y_meas at the first task's ticks is the first task's reading.
  for (std::size_t k = 0; k < alone.first.size(); ++k) {
    CHECK(alone.log.y_meas[k] == alone.first[k]);
  }
}
