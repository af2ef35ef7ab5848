// Sampling jitter (docs/timing.md): how late each tick is against the distribution asked
// for (the sample mean and spread of 10^5 draws against the closed-form moments, within
// four standard errors), and the tick times a controller really sees in a run: a plant
// whose state is the time itself (a frictionless rotor of J = 1 under a load of -1 N m,
// so w(t) = t), sampled by a jittered task and by one on time.
#include "cosim/engine/tick_jitter.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "cosim/core/error.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/models/rotor.hpp"
#include "tests/engine/run_options.hpp"

using namespace cosim;

namespace {

constexpr std::int64_t kDraws = 100'000;

struct Moments {
  double mean = 0.0, std = 0.0;
};

Moments moments(const TickJitter& j) {
  double sum = 0.0, sum_sq = 0.0;
  for (std::int64_t k = 0; k < kDraws; ++k) {
    const auto late = static_cast<double>(j.lateness(k));
    REQUIRE(late >= 0.0);
    REQUIRE(late <= static_cast<double>(j.max_late));
    sum += late;
    sum_sq += late * late;
  }
  const double n = static_cast<double>(kDraws);
  const double mean = sum / n;
  return {mean, std::sqrt((sum_sq - n * mean * mean) / (n - 1.0))};
}

double phi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); }
double Phi(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

// Keeps the value a task's controller was handed at each tick: here, the time.
class RecordingController final : public DiscreteController {
 public:
  explicit RecordingController(std::vector<double>& seen) : seen_(seen) {}
  std::size_t measurement_count() const override { return 1; }
  double update(double, std::span<const double> m) override {
    seen_.push_back(m[0]);
    return 0.0;
  }
  nlohmann::json describe() const override { return nlohmann::json::object(); }

 private:
  std::vector<double>& seen_;
};

constexpr SimTime kPeriod = 1'000'000;  // 1 ms

// A frictionless rotor of J = 1, whose load the run sets to -1 N m so that w(t) = t.
// Returns its input `torque`.
std::size_t assemble_clock(Plant& plant) {
  plant.add(std::make_unique<Rotor>("rotor", RotorParameters{1.0, 0.0, 0.0, 0.0}));
  const std::size_t torque = plant.connect_input("torque", "rotor.torque");
  plant.connect_input("tau_load", "rotor.tau_load");
  plant.finalize();
  return torque;
}

struct TickTimes {
  std::vector<double> jittered, second;  // s
};

// Task 0 at kPeriod with `jitter`; with_second, task 1 every 0.7 ms with its own jitter.
TickTimes run_clock(const TickJitter& jitter, bool with_second) {
  Plant plant;
  const std::size_t torque = assemble_clock(plant);
  Simulator sim(plant, {0.0, 0.0}, test::run_options(0.5, 0.01));
  sim.set_reference(constant_signal(0.0));
  sim.set_output(*plant.find_output("rotor.w"), nullptr);
  sim.add_input_signal(*plant.find_input("tau_load"), constant_signal(-1.0));  // w' = 1
  sim.set_command_input(torque);
  TickTimes times;
  const Sampler clock(Sampler::Source::state, *plant.find_state("rotor.w"));
  sim.add_control_task({PeriodicTask(kPeriod, 0, jitter),
                        0,
                        std::make_unique<RecordingController>(times.jittered),
                        {clock},
                        torque});
  if (with_second) {
    TickJitter other = jitter;
    other.seed += 1;
    other.max_late = 300'000;
    sim.add_control_task({PeriodicTask(700'000, 0, other),
                          0,
                          std::make_unique<RecordingController>(times.second),
                          {clock},
                          std::nullopt});  // drives nothing: it only samples
  }
  sim.run();
  return times;
}

}  // namespace

TEST_CASE("uniform jitter has the mean and spread of U[0, max]", "[jitter]") {
  TickJitter j{TickJitter::Distribution::uniform, 20'000, 0.0, 0.0, 7};
  const Moments m = moments(j);
  const double max = 20'000.0, sigma = max / std::sqrt(12.0);
  CHECK(std::abs(m.mean - max / 2.0) < 4.0 * sigma / std::sqrt(double(kDraws)));
  CHECK(m.std == Approx(sigma).epsilon(0.01));
  // A pure function of (seed, k): drawn backwards, the same ticks; another seed, others.
  std::vector<SimTime> forward, backward(100);
  for (std::int64_t k = 0; k < 100; ++k) forward.push_back(j.lateness(k));
  for (std::int64_t k = 99; k >= 0; --k) backward[std::size_t(k)] = j.lateness(k);
  CHECK(forward == backward);
  TickJitter other = j;
  other.seed = 8;
  int same = 0;
  for (std::int64_t k = 0; k < 100; ++k) same += j.lateness(k) == other.lateness(k);
  CHECK(same < 5);
}

TEST_CASE("normal jitter has the moments of the normal truncated to [0, max]", "[jitter]") {
  // N(5 us, (1.5 us)^2) on [0, 8 us]: both bounds within reach (3.3 and 2 std away).
  const double mu = 5'000.0, s = 1'500.0, lo = 0.0, hi = 8'000.0;
  TickJitter j{TickJitter::Distribution::normal, 8'000, mu, s, 11};
  const Moments m = moments(j);
  // The truncated normal's mean and variance (Johnson, Kotz & Balakrishnan, 10.1).
  const double a = (lo - mu) / s, b = (hi - mu) / s, Z = Phi(b) - Phi(a);
  const double mean = mu + s * (phi(a) - phi(b)) / Z;
  const double var =
      s * s * (1.0 + (a * phi(a) - b * phi(b)) / Z - std::pow((phi(a) - phi(b)) / Z, 2.0));
  CHECK(std::abs(m.mean - mean) < 4.0 * std::sqrt(var / double(kDraws)));
  CHECK(m.std == Approx(std::sqrt(var)).epsilon(0.01));
}

TEST_CASE("a jittered task samples the plant at its late ticks, and only its own", "[jitter]") {
  const TickJitter jitter{TickJitter::Distribution::uniform, 400'000, 0.0, 0.0, 3};
  const TickTimes alone = run_clock(jitter, false);
  // Every tick due by the end of the run at 0.5 s, and no other.
  std::size_t due = 0;
  while (SimTime(due) * kPeriod + jitter.lateness(std::int64_t(due)) <= 500'000'000) ++due;
  REQUIRE(alone.jittered.size() == due);
  for (std::size_t k = 0; k < alone.jittered.size(); ++k) {
    const auto i = static_cast<std::int64_t>(k);
    const double t_s = simtime_to_seconds(i * kPeriod + jitter.lateness(i));
    CHECK(alone.jittered[k] == Approx(t_s).margin(1e-12));
  }
  // A second task with its own jitter changes none of the first task's ticks.
  const TickTimes both = run_clock(jitter, true);
  // (The same times: the clock's rounding differs with the other stops, far below 1 ns.)
  REQUIRE(both.jittered.size() == alone.jittered.size());
  for (std::size_t k = 0; k < alone.jittered.size(); ++k) {
    CHECK(both.jittered[k] == Approx(alone.jittered[k]).margin(1e-12));
  }
  REQUIRE(!both.second.empty());
  // Without jitter the ticks are on time.
  const TickTimes punctual = run_clock(TickJitter{}, false);
  for (std::size_t k = 0; k < punctual.jittered.size(); ++k) {
    CHECK(punctual.jittered[k] == Approx(simtime_to_seconds(SimTime(k) * kPeriod)).margin(1e-12));
  }
}

TEST_CASE("jitter must stay below the period, with the delay", "[jitter]") {
  const TickJitter late{TickJitter::Distribution::uniform, kPeriod, 0.0, 0.0, 0};
  CHECK_THROWS_AS(PeriodicTask(kPeriod, 0, late), InputError);
  // 0.6 ms late plus a 0.5 ms delay would write the hold after the next tick.
  Plant plant;
  const std::size_t torque = assemble_clock(plant);
  Simulator sim(plant, {0.0, 0.0}, test::run_options(0.1, 0.01));
  std::vector<double> seen;
  const TickJitter j{TickJitter::Distribution::uniform, 600'000, 0.0, 0.0, 0};
  CHECK_THROWS_WITH(sim.add_control_task({PeriodicTask(kPeriod, 0, j),
                                          500'000,
                                          std::make_unique<RecordingController>(seen),
                                          {Sampler(Sampler::Source::state, 1)},
                                          torque}),
                    Catch::Contains("delay plus its largest jitter"));
}
