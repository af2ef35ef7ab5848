// `--set key.path=value` (load_scenario's overrides): it changes the run as if the file
// said so, it is validated like the file, and a path that leads nowhere is a clear error.
#include <algorithm>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cosim/analysis/loop_poles.hpp"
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
  // An error at a mapping or list of the file that the override changed says so too.
  CHECK_THROWS_WITH(build("controller.type=pid"),
                    Catch::Contains(" (changed by --set): controller.Kp: missing (required)"));
  CHECK_THROWS_WITH(build("controller.states.0=x"),
                    Catch::Contains(" (changed by --set): controller.states: 'x' is not"));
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
             Catch::StartsWith(kStateFeedback + " (--set): controller.period.s=1: ") &&
                 Catch::Contains("'period' is a value, not a mapping"));
  CHECK_THAT(message_of("specs.3.max=1"),
             Catch::Contains("'3' is not an index of that list (3 items)"));
  CHECK_THAT(message_of("specs.first.max=1"), Catch::Contains("'first' is not an index"));
  CHECK_THAT(message_of("controller.period"), Catch::Contains("expected key.path=value"));
  CHECK_THAT(message_of("controller..period=1"), Catch::Contains("empty key in the path"));
}

TEST_CASE("an override sets a list, a key holding dots and an entry of compare:", "[overrides]") {
  const std::string free_response = COSIM_SOURCE_DIR "/scenarios/dc_motor/free_response.yaml";
  const Scenario s = load_scenario(free_response, {"plant.initial_state.\"rotor.w\"=5",
                                                   "compare.controller.period=[0.1, 0.05]"});
  const auto w = std::find_if(s.plant.initial_state.begin(), s.plant.initial_state.end(),
                              [](const auto& x) { return x.value.first == "rotor.w"; });
  REQUIRE(w != s.plant.initial_state.end());
  CHECK(w->value.second == 5.0);
  CHECK(w->location == free_response + " (--set)");
  REQUIRE(s.compare.size() == 1);
  CHECK(s.compare[0].key == "controller.period");
  CHECK(s.compare[0].values == std::vector<std::string>{"0.1", "0.05"});

  // K as a list: three gains for the three states, the design's report shows them.
  ScenarioRun run(load_scenario(kStateFeedback, {"controller.K=[100, 10, 0.1]"}));
  CHECK(controller_report(run).at("K") == nlohmann::json::array({100.0, 10.0, 0.1}));
  const auto build = [](const std::string& assignment) {
    const ScenarioRun built(load_scenario(kStateFeedback, {assignment}));
  };
  CHECK_THROWS_WITH(build("controller.K=[100, 10]"), Catch::Contains(" (--set): controller.K"));
}
