// A small valid scenario as text, and the edits the bad-input tests make to it: each
// test replaces one line of it, so each bad file differs from a good one in one place.
#pragma once

#include <string>

namespace cosim::test {

// Valid: a converter driving a rotor, state feedback at 0.1 s, one spec. Every line
// is unique, so a line can be named by its text.
inline const std::string kTinyScenario = R"(name: tiny
duration: 1.0
log_period: 0.01
solver:
  method: bdf
plant:
  components:
    converter: {type: converter, tau: 0.1}
    rotor:
      type: rotor
      J: 1.0
      b: 1.0
  connections:
    - converter.u -> rotor.torque
  inputs:
    v: converter.v
    tau_load: rotor.tau_load
  output: rotor.theta
controller:
  type: state_feedback
  period: 0.1
  states: [rotor.theta, rotor.w, converter.u]
  K: [1.0, 1.0, 0.1]
  kr: 1.0
setpoint: {type: step, value: 1.0}
disturbances:
  inputs:
    tau_load: {type: constant, value: 0.0}
specs:
  - {metric: overshoot_pct, max: 100.0}
)";

// `text` with its one line equal to `line` replaced by `replacement` (which may hold
// several lines, or be empty to delete the line). Throws when `line` is not there.
std::string replace_line(const std::string& text, const std::string& line,
                         const std::string& replacement);

// The 1-based number of the first line of `text` that contains `fragment`.
int line_of(const std::string& text, const std::string& fragment);

}  // namespace cosim::test
