// Nonlinear blocks that any component's port can pass through: a block reads input u
// and gives output y, wired like any component (`motor.torque -> limit.u`,
// `limit.y -> rotor.torque`). Each has modes (the piece of its curve in force, a relay's
// on or off, a quantizer's level): within an integration step its output (for a block with
// memory, its rate) is the smooth function of its mode, and the step ends where the input
// (or u - y) crosses a threshold (CVODE's root finding, docs/timing.md), so the integrator
// never steps over a corner or a jump.
//
// A threshold is passed at a located crossing, or, at an event of the run where the
// input jumped (a held command), when the input lies beyond it by more than
// kThresholdBand times the block's scale: the crossing CVODE locates lies within its time
// tolerance of the threshold, and the mode it set must not flip back at the next event
// for a rounding's worth of input.
#pragma once

#include "cosim/engine/component_registry.hpp"

namespace cosim {

inline constexpr double kThresholdBand = 1e-9;

// type "saturation": lower, upper (lower < upper). y = u clamped to [lower, upper].
std::unique_ptr<Component> make_saturation(ComponentContext& context);

// type "dead_zone": lower, upper (lower < upper). y = 0 in [lower, upper], else u minus
// the nearer end: u - upper above, u - lower below.
std::unique_ptr<Component> make_dead_zone(ComponentContext& context);

// type "quantizer": step q > 0. y = q round(u / q), changing level where u crosses a
// half-step (k + 1/2) q.
std::unique_ptr<Component> make_quantizer(ComponentContext& context);

// type "relay": on_point, off_point (off_point < on_point), on_value, off_value (default
// 1 and -1). Off at the start; switches on where u rises through on_point and off where
// it falls through off_point (hysteresis of on_point - off_point).
std::unique_ptr<Component> make_relay(ComponentContext& context);

// The blocks with memory: one state y (the output, starting at y0, default 0) that
// follows u through a lag of time constant Td (s, > 0, default 1 ms), the modes being the
// corners of e = u - y.
//
// type "rate_limiter": rising (> 0), falling (< 0, default -rising), in units of u per s.
// dy/dt = clamp((u - y) / Td, falling, rising), Modelica.Blocks.Nonlinear.SlewRateLimiter.
std::unique_ptr<Component> make_rate_limiter(ComponentContext& context);

// type "backlash": width (>= 0, units of u), the total gap. dy/dt = 0 while
// |u - y| <= width / 2 (y held), else (u - y -+ width / 2) / Td (pushed up or down).
std::unique_ptr<Component> make_backlash(ComponentContext& context);

}  // namespace cosim
