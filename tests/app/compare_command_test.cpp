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
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

const std::string kLead = COSIM_SOURCE_DIR "/scenarios/antenna/lead_discretization.yaml";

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
}
