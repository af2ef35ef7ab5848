// YAML text to a ParameterNode tree: the one place cosim reads YAML. Every node keeps its
// line; a mapping with a key written twice is refused (YAML forbids it, yaml-cpp keeps
// one of the two silently, and a second `period:` must not pass unnoticed). So are text
// that is not UTF-8, a quote that is never closed, an alias inside the value it names (an
// endless value), a second document, nesting deeper than kMaxNestingDepth, a mapping of more
// than kMaxMappingKeys keys, and a document larger than the limits file_bytes and
// yaml_values (core/resource_limits.hpp) allow.
#pragma once

#include <string>

#include "cosim/core/parameter_node.hpp"
#include "cosim/core/resource_limits.hpp"

namespace cosim {

// Mappings and lists inside each other: no scenario needs more than a handful, and the
// readers above recurse once per level (yaml-cpp itself stops at 2000).
inline constexpr int kMaxNestingDepth = 100;
// Keys of one mapping: a scenario's have tens; the readers look a key up by its name in a
// list of them, so that a mapping of a million keys would take hours.
inline constexpr std::size_t kMaxMappingKeys = 1000;

// The document in `file`; throws InputError naming the file (and the line) when it cannot
// be read (a folder, a file without read permission), is empty, or is not valid YAML.
ParameterNode load_yaml_file(const std::string& file,
                             const ResourceLimits& limits = ResourceLimits());

// The document in `text`, reported as coming from `file`.
ParameterNode parse_yaml_text(const std::string& text, const std::string& file,
                              const ResourceLimits& limits = ResourceLimits());

// A value written on the command line in `--set ASSIGNMENT` (a flow list such as [-1, -2],
// or a mapping), for the scenario `file`: its nodes have no line, and an error names
// "FILE (--set): ASSIGNMENT".
ParameterNode parse_yaml_value(const std::string& text, const std::string& file,
                               const std::string& assignment,
                               const ResourceLimits& limits = ResourceLimits());

}  // namespace cosim
