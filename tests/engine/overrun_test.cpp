// Execution times and overruns (docs/timing.md "Execution time and overruns"): a task whose
// computation outlasts its period skips the releases that come while it computes, or starts
// its next job late. Checked on a plant that measures time and the held command: a
// frictionless rotor `clock` under a load of -1 N m (w = t) and a rotor `meter` of J = 1
// driven by the command (w = the integral of u). The controller's command is its job's
// number, so that u steps up by 1 at each write and the integral at time t is the sum of
// t - w_j over the writes w_j before t. The schedule the test expects is worked out here
// from the releases and the jobs' computation times; the times' distribution is checked
// against its closed form.
#include "cosim/engine/execution_time.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "cosim/core/error.hpp"
#include "cosim/engine/simulator.hpp"
#include "cosim/models/rotor.hpp"
#include "tests/engine/run_options.hpp"

using namespace cosim;

namespace {

constexpr SimTime kPeriod = 1'000'000;  // 1 ms
constexpr SimTime kDelay = 200'000;     // 0.2 ms, the shortest computation
constexpr SimTime kExtra = 1'400'000;   // up to 1.4 ms more: 0.2 to 1.6 ms in all

struct Sample {
  double t_s, integral_of_u;
};

// Reads [clock.w, meter.w] = [t, integral of u]; commands 1, 2, 3, ... job by job.
class JobCounter final : public DiscreteController {
 public:
  explicit JobCounter(std::vector<Sample>& seen) : seen_(seen) {}
  std::size_t measurement_count() const override { return 2; }
  double update(double, std::span<const double> m) override {
    seen_.push_back({m[0], m[1]});
    return static_cast<double>(seen_.size());
  }
  nlohmann::json describe() const override { return nlohmann::json::object(); }

 private:
  std::vector<Sample>& seen_;
};

ExecutionSpread spread(OverrunPolicy policy, std::uint64_t seed) {
  return {TickJitter{TickJitter::Distribution::uniform, kExtra, 0.0, 0.0, seed}, policy};
}

struct Job {
  SimTime start, finish;
};

struct Schedule {
  std::vector<Job> jobs;
  TaskOverruns counts;
};

// The jobs of a task released every kPeriod until end, as the policy says.
Schedule expected_schedule(const ExecutionSpread& e, SimTime end) {
  Schedule s;
  SimTime free = 0;  // when the last job finishes
  for (std::int64_t k = 0; k * kPeriod <= end; ++k) {
    const SimTime release = k * kPeriod;
    SimTime start = release;
    if (release < free) {
      if (e.overrun == OverrunPolicy::skip) {
        ++s.counts.skipped;
        continue;
      }
      start = free;
    }
    if (start > end) break;
    s.counts.late_starts += start > release;
    const SimTime finish = start + kDelay + e.of_job(k);
    s.counts.overruns += finish > release + kPeriod;
    s.jobs.push_back({start, finish});
    free = finish;
  }
  s.counts.jobs = static_cast<long>(s.jobs.size());
  return s;
}

struct Run {
  std::vector<Sample> seen;
  TaskOverruns counts;
};

Run run_jobs(const ExecutionSpread& e, double duration_s) {
  Plant plant;
  const RotorParameters free_rotor{1.0, 0.0, 0.0, 0.0};
  plant.add(std::make_unique<Rotor>("clock", free_rotor));
  plant.add(std::make_unique<Rotor>("meter", free_rotor));
  const std::size_t torque = plant.connect_input("torque", "meter.torque");
  plant.connect_input("tau_load", "clock.tau_load");
  plant.finalize();
  Simulator sim(plant, {0.0, 0.0, 0.0, 0.0}, test::run_options(duration_s, 0.01));
  sim.set_reference(constant_signal(0.0));
  sim.set_output(*plant.find_output("clock.w"), nullptr);
  sim.add_input_signal(*plant.find_input("tau_load"), constant_signal(-1.0));  // clock.w = t
  sim.set_command_input(torque);
  Run r;
  const std::size_t task =
      sim.add_control_task({PeriodicTask(kPeriod, 0),
                            kDelay,
                            std::make_unique<JobCounter>(r.seen),
                            {Sampler(Sampler::Source::state, *plant.find_state("clock.w")),
                             Sampler(Sampler::Source::state, *plant.find_state("meter.w"))},
                            torque});
  sim.set_task_execution(task, e);
  const RunStats stats = sim.run();
  REQUIRE(stats.overruns.size() == 1);
  r.counts = stats.overruns[0];
  CHECK(stats.controller_ticks == r.counts.jobs);
  return r;
}

void check_against_schedule(const ExecutionSpread& e) {
  constexpr double duration_s = 0.2;
  const Run run = run_jobs(e, duration_s);
  const Schedule expected = expected_schedule(e, seconds_to_simtime(duration_s));
  REQUIRE(run.seen.size() == expected.jobs.size());
  CHECK(run.counts.jobs == expected.counts.jobs);
  CHECK(run.counts.overruns == expected.counts.overruns);
  CHECK(run.counts.skipped == expected.counts.skipped);
  CHECK(run.counts.late_starts == expected.counts.late_starts);
  CHECK(expected.counts.overruns > 20);  // the case is one of many overruns
  for (std::size_t j = 0; j < expected.jobs.size(); ++j) {
    const double t_s = simtime_to_seconds(expected.jobs[j].start);
    INFO("job " << j << ", started at " << t_s << " s");
    CHECK(run.seen[j].t_s == Approx(t_s).margin(1e-12));
    // Each earlier job's command arrived when it finished: u stepped up by 1 there.
    double integral = 0.0;
    for (std::size_t i = 0; i < j; ++i) {
      integral += std::max(0.0, t_s - simtime_to_seconds(expected.jobs[i].finish));
    }
    // To 1e-9: each write time to 1 ns.
    CHECK(run.seen[j].integral_of_u == Approx(integral).margin(1e-9));
  }
}

}  // namespace

TEST_CASE("a job computing past the next release makes its task skip the releases until it ends",
          "[overrun]") {
  check_against_schedule(spread(OverrunPolicy::skip, 5));
}

TEST_CASE("under overrun: delay, the next job starts late, when the one computing ends",
          "[overrun]") {
  check_against_schedule(spread(OverrunPolicy::delay, 5));
}

TEST_CASE("jobs overrun as often as their computation time's distribution says", "[overrun]") {
  // Computation times U[0.2, 1.6] ms over a 1 ms period: P(overrun) = 0.6 / 1.4, and below
  // two periods each overrun skips exactly one release. Whether a job runs depends on the
  // draws before it only, so the jobs' times are independent draws from the distribution.
  const Run run = run_jobs(spread(OverrunPolicy::skip, 9), 10.0);
  const double p = 0.6 / 1.4, n = static_cast<double>(run.counts.jobs);
  REQUIRE(run.counts.jobs > 5000);
  CHECK(std::abs(static_cast<double>(run.counts.overruns) / n - p) <
        4.0 * std::sqrt(p * (1.0 - p) / n));
  // (The last job's overrun may skip a release after the end, which is not counted.)
  CHECK(run.counts.overruns - run.counts.skipped >= 0);
  CHECK(run.counts.overruns - run.counts.skipped <= 1);
  CHECK(run.counts.jobs + run.counts.skipped == 10001);  // every release, run or skipped
  CHECK(run.counts.late_starts == 0);
}

TEST_CASE("an execution time is for a task of a continuous plant that was added", "[overrun]") {
  Plant plant;
  plant.add(std::make_unique<Rotor>("clock", RotorParameters{1.0, 0.0, 0.0, 0.0}));
  plant.connect_input("torque", "clock.torque");
  plant.finalize();
  Simulator sim(plant, {0.0, 0.0}, test::run_options(0.1, 0.01));
  CHECK_THROWS_AS(sim.set_task_execution(0, spread(OverrunPolicy::skip, 1)), InputError);
}
