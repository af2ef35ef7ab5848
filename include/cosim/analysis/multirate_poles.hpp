// The closed-loop poles of several digital controllers at their own periods around one
// plant (a cascade), lifted to their common period T, the least common multiple of the
// periods in the engine's nanoseconds: the eigenvalues of the monodromy matrix that takes
// the autonomous loop (set-point 0, no disturbance) from just before t = 0 to just before
// t = T, every controller ticking (its state and the order of the ticks:
// analysis/lifted_loop.hpp).
// A hold written at t = 0 before anything reads it contributes a zero column to the
// monodromy matrix, a pole at z = 0 of no dynamics: it is left out. A cascade is stable
// when every lifted pole is inside the unit circle (z at the common period).
#pragma once

#include <optional>
#include <span>
#include <string>

#include "cosim/analysis/loop_poles.hpp"
#include "cosim/engine/sim_time.hpp"

namespace cosim {

struct LinearLoop;

// The lifted poles, or why the loop has none.
struct MultirateLoopPoles {
  std::optional<LoopPoles> poles;
  std::string refusal;  // when poles is empty
};

// The loop of loop.controllers around loop.model, the last controller driving
// loop.command and any other its own plant input, with their offsets and computation
// delays. Refused: a controller with jitter, an execution time that varies, a first-order
// or triangle hold, or without a linear law (an error feedback C(z), or a state feedback u = -K x +
// kr r over every plant state, with one command or several); a common period of more than
// kMaxLiftedTicks ticks.
MultirateLoopPoles multirate_loop_poles(const LinearLoop& loop);

inline constexpr double kMaxLiftedTicks = 1.0e5;

// The least common multiple of periods [ns] (not empty), none when it spans more than
// kMaxLiftedTicks of the shortest (periods a nanosecond apart have an enormous one).
std::optional<SimTime> common_period(std::span<const SimTime> periods);

}  // namespace cosim
