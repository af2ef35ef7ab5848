// The variants `cosim compare` runs (analysis/comparison): the combinations of a
// scenario's `compare:` section, their folders, and the analog baseline added only for a
// controller that has one (ScenarioRun::has_analog_baseline) and only once.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "cosim/analysis/comparison.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;

namespace {

const std::string kScenarios = COSIM_SOURCE_DIR "/scenarios/";

bool has_analog_baseline(const std::string& file, const std::vector<std::string>& overrides = {}) {
  return ScenarioRun(load_scenario(kScenarios + file, overrides)).has_analog_baseline();
}

std::vector<CompareVariant> variants_of(const Scenario& scenario) {
  return compare_variants(scenario, ScenarioRun(scenario).has_analog_baseline());
}

}  // namespace

TEST_CASE("a continuous controller has an analog baseline, digital or analog; others do not",
          "[compare]") {
  CHECK(has_analog_baseline("antenna/lead_discretization.yaml"));
  CHECK(has_analog_baseline("antenna/lead_discretization.yaml",
                            {"controller.discretize.method=none"}));
  CHECK(has_analog_baseline("dc_motor/analog_baseline.yaml"));
  CHECK_FALSE(has_analog_baseline("antenna/pid_limited.yaml"));
  CHECK_FALSE(has_analog_baseline("antenna/state_feedback.yaml"));
  CHECK_FALSE(has_analog_baseline("discrete/deadbeat_first_order.yaml"));
}

TEST_CASE("compare variants: every combination, the last key fastest, then the analog baseline",
          "[compare]") {
  const std::vector<CompareVariant> v =
      variants_of(load_scenario(kScenarios + "dc_motor/digital_tustin.yaml"));
  // 4 discretizations x 5 periods, and the analog baseline the list does not have.
  REQUIRE(v.size() == 21);
  CHECK(v[0].label == "discretize=tustin period=1.0e-3");
  CHECK(v[0].assignments ==
        std::vector<std::string>{"controller.discretize=tustin", "controller.period=1.0e-3"});
  CHECK(v[0].folder == "01_discretize_tustin_period_1.0e-3");
  CHECK(v[1].label == "discretize=tustin period=1.0e-4");
  CHECK(v[5].label == "discretize=backward_euler period=1.0e-3");
  CHECK(v[19].folder == "20_discretize_zoh_period_1.0e-5");
  CHECK(v[20].label == "analog baseline");
  CHECK(v[20].assignments == std::vector<std::string>{"controller.discretize=none"});
  CHECK(v[20].folder == "21_analog_baseline");
}

TEST_CASE("compare variants: a listed discretize=none is the analog baseline, not added again",
          "[compare]") {
  const std::vector<CompareVariant> v =
      variants_of(load_scenario(kScenarios + "antenna/lead_discretization.yaml"));
  REQUIRE(v.size() == 4);
  CHECK(v[0].label == "method=forward_euler");
  CHECK(v[0].folder == "01_method_forward_euler");
  CHECK(v[3].label == "analog baseline");
  CHECK(v[3].assignments == std::vector<std::string>{"controller.discretize.method=none"});
  CHECK(v[3].folder == "04_analog_baseline");
}

TEST_CASE("compare variants: no analog baseline for a pid or state-feedback controller",
          "[compare]") {
  const test::TempDir dir;
  const std::string pid = test::read_text(kScenarios + "antenna/pid_limited.yaml");
  const Scenario pid_periods = load_scenario(
      dir.write("pid.yaml", pid + "compare:\n  controller.period: [0.1, 0.05]\n"), {});
  const std::vector<CompareVariant> p = variants_of(pid_periods);
  REQUIRE(p.size() == 2);
  CHECK(p[1].label == "period=0.05");
  CHECK(p[1].folder == "02_period_0.05");

  const std::vector<CompareVariant> s =
      variants_of(load_scenario(kScenarios + "antenna/sine_tracking.yaml"));
  REQUIRE(s.size() == 3);
  for (const CompareVariant& variant : s) CHECK(variant.label != "analog baseline");
}
