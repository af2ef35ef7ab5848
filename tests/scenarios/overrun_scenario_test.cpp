// scenarios/antenna/task_overrun.yaml and controller.execution in a scenario: the
// computations' counts against the releases the run has, the same run from the same seed,
// the description summary.json gives, and the input errors. The schedule itself (when each
// job starts, when its command arrives) is checked in tests/engine/overrun_test.cpp.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "cosim/analysis/loop_poles.hpp"
#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/core/error.hpp"
#include "tests/scenarios/finished_run.hpp"

using namespace cosim;

namespace {

const std::string kOverrun = COSIM_SOURCE_DIR "/scenarios/antenna/task_overrun.yaml";
const std::string kCascade = COSIM_SOURCE_DIR "/scenarios/dc_motor/cascade.yaml";
constexpr long kReleases = 101;  // 5 s at T = 0.05 s, t = 0 and t = 5 s included

}  // namespace

TEST_CASE("task_overrun.yaml's jobs and skipped ticks add up to its ticks",
          "[scenarios][overrun]") {
  const test::FinishedRun r = test::run_to_end(kOverrun);
  REQUIRE(r.stats.overruns.size() == 1);
  const TaskOverruns& skip = r.stats.overruns[0];
  CHECK(skip.jobs + skip.skipped == kReleases);
  CHECK(skip.jobs == r.stats.controller_ticks);
  // 5 to 70 ms against 50 ms: P(overrun) = 20 / 65, about 30 of ~100 jobs.
  CHECK(skip.overruns > 10);
  CHECK(skip.skipped >= skip.overruns - 1);  // one tick each, the last maybe after the end
  CHECK(skip.late_starts == 0);
  CHECK(r.run->controller_description()["execution"] == nlohmann::json{{"min", 0.005},
                                                                       {"max", 0.07},
                                                                       {"distribution", "uniform"},
                                                                       {"seed", 4},
                                                                       {"overrun", "skip"}});

  const test::FinishedRun d = test::run_to_end(kOverrun, {"controller.execution.overrun=delay"});
  const TaskOverruns& delay = d.stats.overruns[0];
  CHECK(delay.skipped == 0);
  CHECK(delay.late_starts >= delay.overruns - 1);  // each overrun delays the next job
  CHECK(delay.jobs > skip.jobs);                   // no tick is dropped, some are late

  // Computations that fit the period never overrun.
  const test::FinishedRun fit = test::run_to_end(kOverrun, {"controller.execution.max=0.04"});
  CHECK(fit.stats.overruns[0].overruns == 0);
  CHECK(fit.stats.overruns[0].jobs == kReleases);
}

TEST_CASE("the same seed gives the same computations, another seed others",
          "[scenarios][overrun]") {
  const test::FinishedRun a = test::run_to_end(kOverrun), b = test::run_to_end(kOverrun);
  CHECK(a.trace.u == b.trace.u);
  CHECK(a.trace.y == b.trace.y);
  const test::FinishedRun other = test::run_to_end(kOverrun, {"controller.execution.seed=5"});
  CHECK(other.trace.y != a.trace.y);
}

TEST_CASE("controller.execution's errors name the file, the key and the reason",
          "[scenarios][overrun]") {
  const auto fails = [](const std::vector<std::string>& overrides) {
    return test::run_to_end(kOverrun, overrides);
  };
  CHECK_THROWS_WITH(fails({"controller.delay=0.001"}),
                    Catch::Contains("controller.execution") &&
                        Catch::Contains("give execution or delay, not both"));
  CHECK_THROWS_WITH(fails({"controller.execution.min=0.05"}),
                    Catch::Contains("controller.execution.min: the shortest computation 0.05 s "
                                    "must be below the period 0.05 s"));
  CHECK_THROWS_WITH(fails({"controller.execution.max=0.001"}),
                    Catch::Contains("controller.execution.max: the longest 0.001 s is below "
                                    "min 0.005 s"));
  CHECK_THROWS_WITH(fails({"controller.execution.overrun=queue"}),
                    Catch::Contains("controller.execution.overrun: unknown policy 'queue' "
                                    "(known: skip, delay)"));
  CHECK_THROWS_WITH(
      fails({"controller.execution.spread=1"}),
      Catch::Contains("controller.execution.spread") && Catch::Contains("unknown key"));
  CHECK_THROWS_WITH(fails({"controller.discretize=none"}),
                    Catch::Contains("controller.execution") && Catch::Contains("has no ticks"));
  // min plus the largest jitter must leave the shortest job inside the period.
  CHECK_THROWS_WITH(fails({"controller.jitter={max: 0.046}"}),
                    Catch::Contains("controller.jitter.max") &&
                        Catch::Contains("plus the delay 0.005 s must stay below the period"));
}

TEST_CASE("a cascade's lifted analysis refuses a controller whose computation time varies",
          "[scenarios][overrun][multirate]") {
  const ScenarioRun run(load_scenario(kCascade, {"controllers.1.execution={max: 4.0e-4}"}));
  CHECK(!loop_poles(run));
  CHECK(multirate_loop_poles(run.linear_loop()).refusal ==
        "the controller 'speed' has an execution time that varies");
}
