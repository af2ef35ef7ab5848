// `--set key.path=value` on the command line: replaces (or adds) one value of a
// scenario's parameter tree before it is parsed, so every override is validated like the
// file itself. List items are addressed by index (specs.0.max=1.2), a key holding dots is
// quoted (plant.initial_state."rotor.w"=5), under compare: the rest of the path is one key
// (compare.controller.period=[0.1,0.05]), and a value in brackets or braces is a YAML
// flow list or mapping (controller.zeros=[-1,-2]).
#pragma once

#include <string>

#include "cosim/core/parameter_node.hpp"

namespace cosim {

// Throws InputError "FILE (--set): ASSIGNMENT: reason" when the assignment is malformed,
// its path runs into a scalar or past the end of a list, or its value is not valid YAML;
// `file` is the scenario's, for the message.
void apply_override(ParameterNode& root, const std::string& assignment, const std::string& file);

}  // namespace cosim
