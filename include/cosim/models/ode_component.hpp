// The plant component `type: ode`: a nonlinear ODE the scenario writes as expressions
// (docs/scenario-format.md, "ode"),
//
//   states:      {theta: 0.3, omega: 0}      names and initial values
//   inputs:      [F]                         names (optional)
//   parameters:  {g: 9.81, l: 0.5}           names and values (optional; --set changes them)
//   derivatives: {theta: omega, omega: g / l * sin(theta) + F}   one per state
//   outputs:     {angle: theta}              names and expressions, in file order
//   operating_point: {theta: 0, F: 0}        where it is linearized (optional; 0 elsewhere)
//
// Expressions read the states, the inputs, the parameters and t [s], with muparser's
// functions and operators (sin, cos, tan, exp, log, ln, sqrt, abs, sign, min, max, tanh,
// atan2, ^, a ? b : c, ...) and pow(x, y). Each is parsed once, at construction; the
// integrator's right-hand side copies x, u and t into the doubles the parsers are bound to
// and runs their bytecode. An output that reads an input is direct feedthrough.
//
// Its linear model (for the controller's design and `cosim analyze`) is the central
// difference of engine/difference_linearization.hpp at the operating point, t = 0.
#pragma once

#include "cosim/engine/component_registry.hpp"

namespace cosim {

std::unique_ptr<Component> make_ode_component(ComponentContext& context);

}  // namespace cosim
