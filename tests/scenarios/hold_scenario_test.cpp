// scenarios/antenna/hold_comparison.yaml: the controller's hold as a scenario key, the
// run and the loop analysis through it, and its input errors.
#include <catch2/catch.hpp>
#include <string>

#include "cosim/analysis/loop_poles.hpp"
#include "cosim/core/error.hpp"
#include "tests/scenarios/finished_run.hpp"

using namespace cosim;

namespace {

const std::string kHolds = COSIM_SOURCE_DIR "/scenarios/antenna/hold_comparison.yaml";

}  // namespace

TEST_CASE("each hold of the comparison runs through it and is analysed through it",
          "[scenarios][hold]") {
  for (const std::string hold : {"foh", "triangle"}) {
    INFO("hold " << hold);
    const test::FinishedRun r = test::run_to_end(kHolds, {"controller.hold=" + hold});
    CHECK(controller_report(*r.run).at("hold") == hold);
    CHECK(!r.stats.solver->exact);  // the input ramps between ticks
    // The analysis's model has the previous command as its last state.
    REQUIRE(r.run->linear_loop().zoh);
    CHECK(r.run->linear_loop().zoh->states() == 4);
    for (const SpecVerdict& v : r.verdicts) CHECK(v.pass);
  }
  // The zero-order hold is the default, and its description says nothing of it.
  const test::FinishedRun zoh = test::run_to_end(kHolds);
  CHECK(!controller_report(*zoh.run).contains("hold"));
  CHECK(zoh.stats.solver->exact);
}

TEST_CASE("a hold's input errors name the file, the line and the key", "[scenarios][hold]") {
  CHECK_THROWS_WITH(test::run_to_end(kHolds, {"controller.hold=second"}),
                    Catch::Contains("hold_comparison.yaml") &&
                        Catch::Contains("controller.hold: unknown hold 'second' (known: zoh, "
                                        "foh, triangle)"));
  CHECK_THROWS_WITH(test::run_to_end(kHolds, {"controller.hold=foh", "controller.delay=0.01"}),
                    Catch::Contains("controller.hold: a foh hold with a computation delay is "
                                    "not modelled yet"));
  CHECK_THROWS_WITH(
      test::run_to_end(kHolds, {"controller.hold=triangle", "controller.discretize=none"}),
      Catch::Contains("controller.hold: an analog controller (discretize: none) has no hold"));
}
