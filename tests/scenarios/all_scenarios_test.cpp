// Every scenario file in the repository loads and builds (what `cosim validate` checks),
// found at run time so that a new file is covered without editing this test.
#include <catch2/catch.hpp>
#include <filesystem>
#include <vector>

#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"

using namespace cosim;

TEST_CASE("every file under scenarios/ validates", "[scenarios]") {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(COSIM_SOURCE_DIR "/scenarios")) {
    const auto ext = entry.path().extension();
    if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml")) files.push_back(entry.path());
  }
  // The seed case 1 files at least; an empty glob would mean a wrong folder.
  REQUIRE(files.size() >= 2);
  for (const auto& file : files) {
    DYNAMIC_SECTION(file.lexically_relative(COSIM_SOURCE_DIR).string()) {
      CHECK_NOTHROW(ScenarioRun(load_scenario(file)));
    }
  }
}
