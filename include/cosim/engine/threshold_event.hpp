// A scenario's threshold event (docs/scenario-format.md, "events"): a plant output crossing
// a level in one direction, located by CVODE's root finding like the plant's own events
// (docs/timing.md, "Threshold events").
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cosim {

struct ThresholdEvent {
  std::string name;
  std::size_t plant_output = 0;
  double level = 0.0;  // in the output's unit
  bool upward = true;  // above: y rises through level; below: y falls through it
  bool stops = false;  // action stop: the run ends at the first crossing; else record
};

// What a run saw of one threshold event.
struct EventCrossings {
  std::string name;
  std::vector<double> times_s;  // every crossing in the event's direction, in order
};

// The event that ended the run early, and when.
struct EventStop {
  std::string name;
  double time_s = 0.0;
};

}  // namespace cosim
