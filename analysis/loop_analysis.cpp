#include "cosim/analysis/loop_analysis.hpp"

#include <cmath>

#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/lti/minimal_realization.hpp"
#include "cosim/lti/root_locus.hpp"

namespace cosim {

namespace {

// Why a spec on a controller with several commands that names none of them reads no gain.
constexpr const char* kSeveralCommandsNote =
    "the controller gives several commands: a gain per command, broken one at a time; name "
    "the one the spec reads with command";

PlantModel plant_model(const ScenarioRun& run) {
  const LinearLoop& loop = run.linear_loop();
  MinimalSplit split = minimal_split(loop.plant);
  const StateSpace& minimal = split.minimal;
  PlantModel p{loop.plant,
               loop.state_names,
               loop.command,
               run.scenario().plant.output.value,
               minimal.states(),
               to_transfer_function(minimal),
               std::nullopt,
               run.plant().linearization_notes(),
               std::move(split.hidden),
               std::move(split.growing)};
  try {
    p.dc_gain = dc_gain(minimal)(0, 0);
  } catch (const InputError&) {
    // An integrating plant: no finite DC gain.
  }
  return p;
}

// Each frequency-domain spec on its loop's gain: the scenario's loop, or the loop of the
// controller it names (spec.loop, one of `loops`).
// return_difference_min on the return difference of the controller it names ("" for the
// single controller:).
FrequencySpecValue return_difference_value(const SpecCheck& spec,
                                           const std::vector<ReturnDifference>& differences) {
  for (const ReturnDifference& d : differences) {
    if (d.name != spec.loop) continue;
    if (!d.least_singular_value) return {std::nan(""), std::nullopt, d.refusal};
    return {*d.least_singular_value, d.at_rad_s, {}};
  }
  return {std::nan(""), std::nullopt,
          "the loop is no controller with several commands: it has no return difference"};
}

std::vector<FrequencySpecResult> frequency_specs(const std::vector<SpecCheck>& specs,
                                                 const std::optional<LoopGainAnalysis>& gain,
                                                 const std::vector<CascadeLoopAnalysis>& loops,
                                                 const std::vector<ReturnDifference>& differences) {
  std::vector<FrequencySpecResult> results;
  for (const SpecCheck& spec : specs) {
    if (!is_frequency_spec(spec)) continue;
    if (is_return_difference_spec(spec)) {
      const FrequencySpecValue v = return_difference_value(spec, differences);
      results.push_back({spec, v, spec.passes(v.value)});
      continue;
    }
    const std::optional<LoopGainAnalysis>* read = &gain;
    std::string refusal = "the loop has no loop gain";
    static const std::optional<LoopGainAnalysis> kNone;
    for (const CascadeLoopAnalysis& loop : loops) {
      if (!names_loop(spec) || loop.name != spec.loop) continue;
      if (spec_reads_loop(spec, loop.name, loop.command)) {
        read = &loop.loop_gain;
        refusal = loop.refusal;
        break;
      }
      read = &kNone;
      refusal = kSeveralCommandsNote;
    }
    const FrequencySpecValue v = *read ? evaluate_frequency_spec(spec, (*read)->gain.L)
                                       : FrequencySpecValue{std::nan(""), std::nullopt, refusal};
    results.push_back({spec, v, spec.passes(v.value)});
  }
  return results;
}

}  // namespace

LoopAnalysis analyze_loop(const ScenarioRun& run) {
  const LinearLoop& loop = run.linear_loop();
  LoopAnalysis a;
  a.scenario = run.scenario().name;
  a.plant = plant_model(run);
  if (!loop.output_names.empty()) a.operating_point = operating_point(run);
  a.zoh = zoh_model(run);
  if (a.zoh) {
    a.delay_s = run.scenario().controller->delay_s;
    a.hold = run.scenario().controller->hold;
    a.zoh_states = loop.state_names;
    if (a.zoh->states() > static_cast<Eigen::Index>(a.zoh_states.size()))
      a.zoh_states.push_back(loop.command + "(k-1)");
  }
  if (run.scenario().controller) {
    a.controller =
        ControllerModel{run.controller_description(), loop.controller, loop.feedback_gain};
  }
  if (loop.lifted()) {
    MultirateLoopPoles lifted = multirate_loop_poles(loop);
    a.closed_loop = std::move(lifted.poles);
    a.closed_loop_refusal = std::move(lifted.refusal);
    for (CascadeLoopGain& l : cascade_loop_gains(loop)) {
      std::optional<LoopGainAnalysis> analysed;
      Roots closed;
      if (l.gain) {
        analysed = LoopGainAnalysis{*l.gain, stability_margins(l.gain->L)};
        const double unit_gain[] = {1.0};
        closed = root_locus(l.gain->L, unit_gain).front();
      }
      a.cascade_loops.push_back({std::move(l.name), l.period_s, std::move(analysed),
                                 std::move(l.refusal), std::move(l.command), std::move(closed)});
    }
    a.return_differences = return_differences(loop);
  } else {
    a.closed_loop = loop_poles(run);
  }
  const std::optional<LoopGain> gain = loop_gain(run);
  if (gain) a.loop_gain = LoopGainAnalysis{*gain, stability_margins(gain->L)};
  a.specs =
      frequency_specs(run.scenario().specs, a.loop_gain, a.cascade_loops, a.return_differences);
  return a;
}

}  // namespace cosim
