// controller.jitter and controller.execution as a scenario writes them: the distributions
// read, and every wrong value refused at its line and key.
#include "assembly/task_timing_spec.hpp"

#include <catch2/catch.hpp>

#include "assembly/yaml_document.hpp"
#include "cosim/core/error.hpp"

using namespace cosim;

namespace {

// jitter's mapping from `text` (one line of flow YAML), for a 1 ms period and `delay_s`.
TickJitter jitter(const std::string& text, double delay_s = 0.0) {
  ParameterMap root(parse_yaml_text("jitter: " + text + "\n", "p.yaml"), "p.yaml", "");
  return parse_tick_jitter(root.map("jitter"), 1e-3, delay_s);
}

}  // namespace

TEST_CASE("a jitter is read in seconds and kept in nanoseconds", "[jitter]") {
  const TickJitter uniform = jitter("{max: 2.0e-5, seed: 3}");
  CHECK(uniform.distribution == TickJitter::Distribution::uniform);
  CHECK(uniform.max_late == 20'000);
  CHECK(uniform.seed == 3);
  CHECK(describe(uniform) ==
        nlohmann::json{{"distribution", "uniform"}, {"max", 2.0e-5}, {"seed", 3}});
  const TickJitter normal =
      jitter("{distribution: normal, mean: 5.0e-6, std: 1.0e-6, max: 2.0e-5}");
  CHECK(normal.distribution == TickJitter::Distribution::normal);
  CHECK(normal.mean_ns == Approx(5'000.0).epsilon(1e-12));
  CHECK(normal.std_ns == Approx(1'000.0).epsilon(1e-12));
  CHECK(normal.seed == 0);
}

TEST_CASE("a wrong jitter is refused at its key", "[jitter]") {
  CHECK_THROWS_WITH(jitter("{max: 6.0e-4}", 5.0e-4),
                    Catch::Contains("p.yaml:1: jitter.max: the largest lateness 0.0006 s plus "
                                    "the delay 0.0005 s must stay below the period 0.001 s"));
  CHECK_THROWS_WITH(jitter("{distribution: poisson, max: 1.0e-5}"),
                    Catch::Contains("jitter.distribution: unknown distribution 'poisson'"));
  CHECK_THROWS_WITH(jitter("{mean: 1.0e-6, max: 1.0e-5}"),
                    Catch::Contains("jitter.mean: goes with distribution: normal"));
  CHECK_THROWS_WITH(jitter("{distribution: normal, mean: 1.0e-6, max: 1.0e-5}"),
                    Catch::Contains("jitter.std: missing"));
  CHECK_THROWS_WITH(jitter("{max: 1.0e-5, seed: -1}"),
                    Catch::Contains("jitter.seed: must be a whole number >= 0"));
  CHECK_THROWS_WITH(jitter("{max: 1.0e-5, seed: 2.5}"),
                    Catch::Contains("jitter.seed: must be a whole number >= 0"));
  CHECK_THROWS_WITH(jitter("{seed: 1}"), Catch::Contains("jitter.max: missing"));
  CHECK_THROWS_WITH(jitter("{max: 1.0e-5, spread: 1}"),
                    Catch::Contains("jitter.spread: unknown key"));
}

namespace {

// execution's mapping from `text`, for a 1 ms period.
ExecutionSpec execution(const std::string& text) {
  ParameterMap root(parse_yaml_text("execution: " + text + "\n", "p.yaml"), "p.yaml", "");
  return parse_execution_time(root.map("execution"), 1e-3);
}

}  // namespace

TEST_CASE("an execution time is its min and the spread above it, in nanoseconds", "[overrun]") {
  const ExecutionSpec uniform = execution("{min: 2.0e-4, max: 1.6e-3, seed: 5}");
  CHECK(uniform.min_s == 2.0e-4);
  CHECK(uniform.spread.extra.distribution == TickJitter::Distribution::uniform);
  CHECK(uniform.spread.extra.max_late == 1'400'000);
  CHECK(uniform.spread.overrun == OverrunPolicy::skip);
  CHECK(describe(uniform) == nlohmann::json{{"min", 2.0e-4},
                                            {"max", 1.6e-3},
                                            {"distribution", "uniform"},
                                            {"seed", 5},
                                            {"overrun", "skip"}});
  // The normal's mean is the computation's; kept as the spread's, above min.
  const ExecutionSpec normal = execution(
      "{min: 1.0e-4, max: 2.0e-3, distribution: normal, mean: 8.0e-4, std: 3.0e-4, overrun: "
      "delay}");
  CHECK(normal.spread.extra.mean_ns == Approx(700'000.0).epsilon(1e-12));
  CHECK(normal.spread.extra.std_ns == Approx(300'000.0).epsilon(1e-12));
  CHECK(normal.spread.overrun == OverrunPolicy::delay);
  CHECK(describe(normal)["mean"] == Approx(8.0e-4).epsilon(1e-12));
  // Without min, from 0; a max equal to min is a constant computation, no spread.
  CHECK(execution("{max: 5.0e-4}").spread.extra.max_late == 500'000);
  CHECK(!execution("{min: 5.0e-4, max: 5.0e-4}").spread.active());
}

TEST_CASE("a wrong execution time is refused at its key", "[overrun]") {
  CHECK_THROWS_WITH(execution("{min: 1.0e-3, max: 2.0e-3}"),
                    Catch::Contains("p.yaml:1: execution.min: the shortest computation 0.001 s "
                                    "must be below the period 0.001 s"));
  CHECK_THROWS_WITH(execution("{min: 5.0e-4, max: 4.0e-4}"),
                    Catch::Contains("execution.max: the longest 0.0004 s is below min 0.0005 s"));
  CHECK_THROWS_WITH(execution("{min: 1.0e-4}"), Catch::Contains("execution.max: missing"));
  CHECK_THROWS_WITH(execution("{max: 2.0e-3, overrun: queue}"),
                    Catch::Contains("execution.overrun: unknown policy 'queue'"));
  CHECK_THROWS_WITH(execution("{max: 2.0e-3, std: 1.0e-4}"),
                    Catch::Contains("execution.std: goes with distribution: normal"));
  CHECK_THROWS_WITH(execution("{max: 2.0e-3, jitter: 1}"),
                    Catch::Contains("execution.jitter: unknown key"));
}
