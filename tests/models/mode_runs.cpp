#include "tests/models/mode_runs.hpp"

#include "cosim/assembly/scenario.hpp"
#include "tests/temp_dir.hpp"

namespace cosim::test {

ModeRun run_with_modes(const std::string& text) {
  const TempDir dir;
  ScenarioRun run(load_scenario(dir.write("plant.yaml", text)));
  ModeRun out;
  out.stats = run.run({&out.trace, &out.modes});
  return out;
}

}  // namespace cosim::test
