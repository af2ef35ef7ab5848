// YAML text to a ParameterNode tree: the one place cosim reads YAML. Every node keeps its
// line; a mapping with a key written twice is refused (YAML forbids it, yaml-cpp keeps
// one of the two silently, and a second `period:` must not pass unnoticed).
#pragma once

#include <string>

#include "cosim/core/parameter_node.hpp"

namespace cosim {

// The document in `file`; throws InputError naming the file (and the line) when it cannot
// be read (a folder, a file without read permission) or is not valid YAML.
ParameterNode load_yaml_file(const std::string& file);

// The document in `text`, reported as coming from `file`.
ParameterNode parse_yaml_text(const std::string& text, const std::string& file);

// A value written on the command line in `--set ASSIGNMENT` (a flow list such as [-1, -2],
// or a mapping), for the scenario `file`: its nodes have no line, and an error names
// "FILE (--set): ASSIGNMENT".
ParameterNode parse_yaml_value(const std::string& text, const std::string& file,
                               const std::string& assignment);

}  // namespace cosim
