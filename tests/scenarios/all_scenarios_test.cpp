// Every scenario file in the repository loads and builds (what `cosim validate` checks),
// and its metrics do not depend on where its output points are kept; the files are found
// at run time so that a new file is covered without editing this test.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cosim/analysis/loop_gain.hpp"
#include "cosim/analysis/run_metrics.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"

using namespace cosim;

namespace {

std::vector<std::filesystem::path> scenario_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(COSIM_SOURCE_DIR "/scenarios")) {
    const auto ext = entry.path().extension();
    if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml")) files.push_back(entry.path());
  }
  // The seed case 1 files at least; an empty glob would mean a wrong folder.
  REQUIRE(files.size() >= 2);
  return files;
}

}  // namespace

TEST_CASE("every file under scenarios/ validates", "[scenarios]") {
  for (const auto& file : scenario_files()) {
    DYNAMIC_SECTION(file.lexically_relative(COSIM_SOURCE_DIR).string()) {
      CHECK_NOTHROW(ScenarioRun(load_scenario(file)));
    }
  }
}

// The points of each loop the specs name, read from the trace's columns: the reference's
// u.NAME, r.NAME (a named set-point) or r, the feedback's column (a state of the same name) or y,
// and its own u.NAME.
std::map<std::string, ColumnPoints> loop_columns(const Scenario& s, const MemoryLog& trace) {
  const auto column = [&](const std::string& name) -> std::span<const double> {
    const auto found = std::find(trace.state_names.begin(), trace.state_names.end(), name);
    REQUIRE(found != trace.state_names.end());
    return trace.states[static_cast<std::size_t>(found - trace.state_names.begin())];
  };
  std::vector<ControllerSpec> controllers = s.outer_controllers;
  if (s.controller) controllers.push_back(*s.controller);
  std::map<std::string, ColumnPoints> loops;
  for (const SpecCheck& spec : s.specs) {
    for (const ControllerSpec& c : controllers) {
      if (spec.loop.empty() || c.name != spec.loop || loops.contains(c.name)) continue;
      // A sensor's true value is its output's.
      std::string feedback = c.feedback;
      for (const SensorSpec& sensor : s.sensors) {
        if (sensor.name == c.feedback) feedback = sensor.output.value;
      }
      const bool exact = !feedback.empty() && feedback != s.plant.output.value;
      const bool named_setpoint =
          std::any_of(s.setpoints.begin(), s.setpoints.end(),
                      [&](const auto& setpoint) { return setpoint.first == c.reference; });
      const std::span<const double> reference = c.reference.empty() ? trace.r
                                                : named_setpoint    ? column("r." + c.reference)
                                                                    : column("u." + c.reference);
      loops.emplace(c.name, ColumnPoints(trace.t_s, reference, exact ? column(feedback) : trace.y,
                                         column("u." + c.name)));
    }
  }
  return loops;
}

// The metrics of a run are read from its temporary point file after the run; the same
// metrics from the run's trace kept in memory (every output point) must be the same
// numbers, for every shipped scenario.
TEST_CASE("every scenario's metrics from its point file equal those of its trace in memory",
          "[scenarios]") {
  for (const auto& file : scenario_files()) {
    DYNAMIC_SECTION(file.lexically_relative(COSIM_SOURCE_DIR).string()) {
      ScenarioRun run(load_scenario(file));
      MemoryLog trace;
      run.run({&trace});
      const RunEvaluation e = evaluate_run(run);
      REQUIRE(run.points().size() == trace.t_s.size());
      if (!e.final_value.exact) CHECK(e.final_value.value == trace.y.back());
      const std::optional<LoopGain> gain = loop_gain(run);
      const std::map<std::string, ColumnPoints> loops = loop_columns(run.scenario(), trace);
      NamedLoops in_memory_loops = named_loops(run);
      in_memory_loops.points = [&](const std::string& loop) -> const OutputPoints& {
        return loops.at(loop);
      };
      RunMetrics in_memory =
          compute_run_metrics(run.scenario(), trace.t_s, trace.r, trace.y, trace.u,
                              gain ? std::optional(gain->L) : std::nullopt,
                              e.final_value.exact_value(), in_memory_loops);
      const std::optional<ErrorGrowth> growth =
          error_growth(ColumnPoints(trace.t_s, trace.r, trace.y));
      REQUIRE(growth.has_value() == e.stability.trace.has_value());
      if (growth) {
        for (int q = 0; q < 4; ++q)
          CHECK(growth->quarter_peaks[q] == e.stability.trace->quarter_peaks[q]);
      }
      if (!e.stability.stable()) continue;  // the metrics are reported undefined
      for (const std::string& name : reported_metric_names(e.metrics)) {
        INFO(name);
        const double stream = metric_value(e.metrics, name);
        const double memory = metric_value(in_memory, name);
        CHECK(((stream == memory) || (std::isnan(stream) && std::isnan(memory))));
      }
    }
  }
}
