// The physical units of the built-in components' parameters, states, inputs and outputs,
// as their headers and docs/scenario-format.md give them, for the axis labels of the
// figures and the tables of the report. The linear components (transfer_function, zpk,
// state_space) and plugins carry the units of the model the user wrote, which cosim does
// not know.
#pragma once

#include <string>

namespace cosim {

// The unit of `port` (a state's, input's or output's local name) of a component of type
// `type`, e.g. "rad/s" for ("rotor", "w"); empty when cosim does not know it.
std::string builtin_port_unit(const std::string& type, const std::string& port);

// The unit of a component parameter, e.g. "kg m^2" for ("rotor", "J"); empty when cosim
// does not know it.
std::string builtin_parameter_unit(const std::string& type, const std::string& parameter);

}  // namespace cosim
