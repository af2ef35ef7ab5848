// YAML text to a ParameterNode tree: the one place cosim reads YAML. Every node keeps its
// line; a mapping with a key written twice is refused (YAML forbids it, yaml-cpp keeps
// one of the two silently, and a second `period:` must not pass unnoticed).
#pragma once

#include <string>

#include "cosim/core/parameter_node.hpp"

namespace cosim {

// The document in `file`; throws InputError naming the file (and the line) when it cannot
// be read or is not valid YAML.
ParameterNode load_yaml_file(const std::string& file);

// The document in `text`, reported as coming from `file`.
ParameterNode parse_yaml_text(const std::string& text, const std::string& file);

}  // namespace cosim
