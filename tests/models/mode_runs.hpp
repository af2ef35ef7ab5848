// Runs of a scenario that keep, besides the trace, the plant's mode changes with their
// times (Observer::mode_change): the tests of components with modes read their events
// from them.
#pragma once

#include <string>
#include <vector>

#include "cosim/assembly/scenario_run.hpp"
#include "cosim/engine/memory_log.hpp"

namespace cosim::test {

struct ModeChangeRecord {
  double t_s;
  std::string component, what;
};

class ModeChanges final : public Observer {
 public:
  void begin(const std::vector<std::string>&) override {}
  void record(const TraceRow&) override {}
  void mode_change(double t_s, const std::string& component, const char* what) override {
    changes.push_back({t_s, component, what});
  }
  std::vector<ModeChangeRecord> changes;
};

struct ModeRun {
  MemoryLog trace;
  ModeChanges modes;
  RunStats stats;
};

// The run of the scenario `text` (written to plant.yaml).
ModeRun run_with_modes(const std::string& text);

}  // namespace cosim::test
