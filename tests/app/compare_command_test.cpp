// `cosim compare`'s files: compare.csv and compare.json, each variant's trace.csv and
// summary.json under variants/, the same bytes for any number of threads, and compare.json
// reporting each variant's metrics, specs and integrator work as its summary.json does.
#include "app/compare_command.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/commands.hpp"
#include "cosim/analysis/comparison.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

const std::string kLead = COSIM_SOURCE_DIR "/scenarios/antenna/lead_discretization.yaml";

// summary.json without its provenance, which holds the wall-clock time of the run.
nlohmann::json without_provenance(const std::filesystem::path& summary_json) {
  nlohmann::json summary = nlohmann::json::parse(read_text(summary_json));
  summary.erase("provenance");
  return summary;
}

void compare_lead(const TempDir& dir, unsigned threads) {
  std::ostringstream terminal;
  REQUIRE(compare_command({kLead, dir.path(), {}}, terminal, threads) == 0);
}

}  // namespace

TEST_CASE("compare writes compare.csv, compare.json and each variant's files", "[compare]") {
  const TempDir dir;
  compare_lead(dir, 0);
  CHECK(std::filesystem::exists(dir.path() / "compare.csv"));
  const auto cmp = nlohmann::json::parse(read_text(dir.path() / "compare.json"));
  REQUIRE(cmp.at("variants").size() == 4);
  for (const auto& v : cmp.at("variants")) {
    const std::filesystem::path folder = dir.path() / v.at("folder").get<std::string>();
    CHECK(std::filesystem::exists(folder / "trace.csv"));
    const auto summary = nlohmann::json::parse(read_text(folder / "summary.json"));
    for (const char* part : {"metrics", "specs", "integrator", "controller"}) {
      INFO(v.at("variant") << ": " << part);
      CHECK(v.at(part) == summary.at(part));
    }
  }
}

TEST_CASE("compare output does not depend on the number of threads", "[compare]") {
  const TempDir one, two;
  compare_lead(one, 1);
  compare_lead(two, 2);
  CHECK(read_text(one.path() / "compare.json") == read_text(two.path() / "compare.json"));
  CHECK(read_text(one.path() / "compare.csv") == read_text(two.path() / "compare.csv"));
  const auto cmp = nlohmann::json::parse(read_text(one.path() / "compare.json"));
  for (const auto& v : cmp.at("variants")) {
    const std::string folder = v.at("folder").get<std::string>();
    INFO(folder);
    CHECK(read_text(one.path() / folder / "trace.csv") ==
          read_text(two.path() / folder / "trace.csv"));
    CHECK(without_provenance(one.path() / folder / "summary.json") ==
          without_provenance(two.path() / folder / "summary.json"));
  }
}

TEST_CASE("a compare variant is the standalone run with the variant's --set, byte for byte",
          "[compare][determinism]") {
  const TempDir dir;
  compare_lead(dir, 2);
  const Scenario scenario = load_scenario(kLead);
  const std::vector<CompareVariant> variants =
      compare_variants(scenario, ScenarioRun(scenario).has_analog_baseline());
  REQUIRE(variants.size() == 4);
  for (const CompareVariant& v : variants) {
    INFO(v.label);
    const auto alone = dir.path() / "alone" / v.folder;
    std::ostringstream terminal;
    run_command({kLead, alone, variant_overrides({}, v)}, terminal);
    const auto folder = dir.path() / "variants" / v.folder;
    CHECK(read_text(alone / "trace.csv") == read_text(folder / "trace.csv"));
    CHECK(without_provenance(alone / "summary.json") ==
          without_provenance(folder / "summary.json"));
  }
}

TEST_CASE("two runs of one scenario write the same bytes", "[run][determinism]") {
  const TempDir dir;
  const std::string noisy = COSIM_SOURCE_DIR "/scenarios/dc_motor/sensor_noise_gaussian.yaml";
  std::ostringstream terminal;
  run_command({noisy, dir.path() / "first", {}}, terminal);
  run_command({noisy, dir.path() / "second", {}}, terminal);
  CHECK(read_text(dir.path() / "first" / "trace.csv") ==
        read_text(dir.path() / "second" / "trace.csv"));
  CHECK(without_provenance(dir.path() / "first" / "summary.json") ==
        without_provenance(dir.path() / "second" / "summary.json"));
}

TEST_CASE("a compare that fails on a later variant leaves none of its variants' folders",
          "[compare]") {
  const TempDir dir;
  const Scenario scenario = load_scenario(kLead);
  const std::vector<CompareVariant> variants =
      compare_variants(scenario, ScenarioRun(scenario).has_analog_baseline());
  // The last variant's folder cannot be made: a file stands where it would be.
  std::filesystem::create_directories(dir.path() / "variants");
  dir.write("variants/" + variants.back().folder, "in the way\n");
  std::ostringstream terminal;
  CHECK_THROWS_AS(compare_command({kLead, dir.path(), {}}, terminal, 1), InputError);
  for (std::size_t i = 0; i + 1 < variants.size(); ++i) {
    CHECK_FALSE(std::filesystem::exists(dir.path() / "variants" / variants[i].folder));
  }
  CHECK_FALSE(std::filesystem::exists(dir.path() / "compare.csv"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "compare.json"));
}
