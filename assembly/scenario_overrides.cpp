#include "cosim/assembly/scenario_overrides.hpp"

#include <charconv>
#include <vector>

#include "cosim/core/error.hpp"

namespace cosim {

namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

// Walks the parts recursively: yaml-cpp's Node assignment copies values, so a path is
// followed by recursion rather than by rebinding one Node variable.
void assign(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
            const std::string& value, const std::string& assignment) {
  const std::string& key = parts[i];
  const bool last = i + 1 == parts.size();
  if (node.IsSequence()) {
    std::size_t index = 0;
    const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), index);
    if (ec != std::errc() || end != key.data() + key.size() || index >= node.size()) {
      throw InputError("--set " + assignment + ": '" + key + "' is not an index of that list (" +
                       std::to_string(node.size()) + " items)");
    }
    if (last) {
      node[index] = value;
    } else {
      assign(node[index], parts, i + 1, value, assignment);
    }
    return;
  }
  if (node.IsScalar()) {
    throw InputError("--set " + assignment + ": '" + parts[i - 1] + "' is a value, not a mapping");
  }
  if (last) {
    node[key] = value;
  } else {
    assign(node[key], parts, i + 1, value, assignment);
  }
}

}  // namespace

void apply_override(YAML::Node& root, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + assignment + ": expected key.path=value");
  }
  const std::vector<std::string> parts = split_path(assignment.substr(0, eq));
  for (const auto& p : parts) {
    if (p.empty()) throw InputError("--set " + assignment + ": empty key in the path");
  }
  assign(root, parts, 0, assignment.substr(eq + 1), assignment);
}

}  // namespace cosim
