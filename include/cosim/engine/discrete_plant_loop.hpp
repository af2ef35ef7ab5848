// The loop of a plant in discrete time, wired into a Simulator: for k = 0 .. samples - 1 at
// t = k T, r(k) = the set-point at t plus its impulses (Kronecker deltas) at that sample;
//   open loop:  u(k) = r(k), y(k) = the plant's output for u(k);
//   closed loop (unity feedback): y(k) from the plant's past (it has no direct
//   feedthrough), u(k) = controller(r(k), y(k)), i.e. C(z) acting on e(k) = r(k) - y(k);
// the observers see (t, r, y, y, u, [k, plant states]), then the plant advances with u(k).
#pragma once

#include <cstdint>
#include <memory>

#include "cosim/engine/discrete_controller.hpp"
#include "cosim/engine/discrete_plant.hpp"
#include "cosim/engine/signal.hpp"
#include "cosim/engine/simulator.hpp"

namespace cosim {

// controller may be null (open loop); when given, it must outlive the Simulator, which
// borrows it. Throws InputError for an impulse of the set-point between two samples, and
// for a feedback loop around a plant with direct feedthrough (y(k) would need u(k), which
// needs y(k)).
std::unique_ptr<Simulator> discrete_plant_loop(DiscretePlant& plant, DiscreteController* controller,
                                               SignalPtr setpoint, double period_s,
                                               std::int64_t samples);

}  // namespace cosim
