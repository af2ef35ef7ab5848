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

// The node a path part names under `node`: a list item by index, a mapping's key (added
// when missing, as is a mapping in place of a null value).
ParameterNode& child(ParameterNode& node, const std::vector<std::string>& parts, std::size_t i,
                     const std::string& assignment) {
  const std::string& key = parts[i];
  if (node.is_list()) {
    std::size_t index = 0;
    const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), index);
    if (ec != std::errc() || end != key.data() + key.size() || index >= node.size()) {
      throw InputError("--set " + assignment + ": '" + key + "' is not an index of that list (" +
                       std::to_string(node.size()) + " items)");
    }
    return node[index];
  }
  if (node.is_scalar()) {
    throw InputError("--set " + assignment + ": '" + parts[i - 1] + "' is a value, not a mapping");
  }
  if (ParameterNode* existing = node.find(key)) return *existing;
  node.insert(key, 0, ParameterNode());
  return *node.find(key);
}

}  // namespace

void apply_override(ParameterNode& root, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + assignment + ": expected key.path=value");
  }
  const std::vector<std::string> parts = split_path(assignment.substr(0, eq));
  for (const auto& p : parts) {
    if (p.empty()) throw InputError("--set " + assignment + ": empty key in the path");
  }
  ParameterNode* node = &root;
  for (std::size_t i = 0; i < parts.size(); ++i) node = &child(*node, parts, i, assignment);
  *node = ParameterNode::scalar(assignment.substr(eq + 1));
}

}  // namespace cosim
