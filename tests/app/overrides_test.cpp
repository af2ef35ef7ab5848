// `--set key.path=value` (load_scenario's overrides): it changes the run as if the file
// said so, it is validated like the file, and a path that leads nowhere is a clear error.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"

using namespace cosim;

namespace {

const std::string kStateFeedback = COSIM_SOURCE_DIR "/scenarios/antenna/state_feedback.yaml";

long controller_ticks(const std::vector<std::string>& overrides) {
  ScenarioRun run(load_scenario(kStateFeedback, overrides));
  return run.run().controller_ticks;
}

}  // namespace

TEST_CASE("an override controller.period=0.05 doubles the controller's rate", "[overrides]") {
  // Ticks at k T for k T <= 5 s, the tick at t = 0 and the one at the end included.
  CHECK(controller_ticks({}) == 51);
  CHECK(controller_ticks({"controller.period=0.05"}) == 101);
}

TEST_CASE("an override replaces a value inside a list item", "[overrides]") {
  const Scenario s = load_scenario(kStateFeedback, {"specs.0.max=0.5", "controller.K.2=0.25"});
  REQUIRE(s.specs.size() == 3);
  CHECK(s.specs[0].metric == "settling_time_5");
  CHECK(s.specs[0].is_upper_bound);
  CHECK(s.specs[0].bound == 0.5);
}

TEST_CASE("an overridden value is validated like the file's", "[overrides]") {
  // Built as `cosim validate` does: the controller factory checks the controller's keys.
  const auto build = [](const std::string& assignment) {
    const ScenarioRun run(load_scenario(kStateFeedback, {assignment}));
  };
  CHECK_THROWS_WITH(build("controller.period=-1"),
                    Catch::Contains("controller.period: must be > 0"));
  CHECK_THROWS_WITH(build("controller.perod=0.05"),
                    Catch::Contains("(--set)") && Catch::Contains("controller.perod: unknown key"));
}

TEST_CASE("a bad --set path is a clear error", "[overrides]") {
  const auto message_of = [](const std::string& assignment) {
    try {
      load_scenario(kStateFeedback, {assignment});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message_of("controller.period.s=1"),
             Catch::StartsWith("--set controller.period.s=1: ") &&
                 Catch::Contains("'period' is a value, not a mapping"));
  CHECK_THAT(message_of("specs.3.max=1"),
             Catch::Contains("'3' is not an index of that list (3 items)"));
  CHECK_THAT(message_of("specs.first.max=1"), Catch::Contains("'first' is not an index"));
  CHECK_THAT(message_of("controller.period"), Catch::Contains("expected key.path=value"));
  CHECK_THAT(message_of("controller..period=1"), Catch::Contains("empty key in the path"));
}
