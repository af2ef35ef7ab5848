// `--set key.path=value` on the command line: replaces (or adds) one scalar of a
// scenario's parameter tree before it is parsed, so every override is validated like the
// file itself. List items are addressed by index: specs.0.max=1.2.
#pragma once

#include "cosim/core/parameter_node.hpp"

#include <string>

namespace cosim {

// Throws InputError when the assignment is malformed or its path runs into a scalar
// or past the end of a list.
void apply_override(ParameterNode& root, const std::string& assignment);

}  // namespace cosim
