#include "cosim/assembly/scenario_overrides.hpp"

#include <algorithm>
#include <charconv>
#include <vector>

#include "assembly/yaml_document.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

// One `--set` assignment being applied; its errors read "FILE (--set): ASSIGNMENT: reason".
class Override {
 public:
  Override(const std::string& assignment, const std::string& file)
      : assignment_(assignment), file_(file) {}

  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(parameter_location(file_, 0) + ": " + assignment_ + ": " + reason);
  }

  void apply(ParameterNode& root) const {
    // Like the file: a name that is not UTF-8 could not be written to summary.json.
    if (const std::optional<std::size_t> bad = invalid_utf8_at(assignment_)) {
      fail("not valid UTF-8 (byte " + std::to_string(*bad) + " is not)");
    }
    const std::size_t eq = assignment_.find('=');
    if (eq == std::string::npos || eq == 0) fail("expected key.path=value");
    const std::vector<std::string> keys = path_keys(assignment_.substr(0, eq));
    ParameterNode* node = &root;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      node->mark_changed_by_override();
      node = &child(*node, keys, i);
    }
    *node = value(assignment_.substr(eq + 1));
  }

 private:
  // The keys of a path: separated by dots, a key in double quotes may hold dots
  // (plant.initial_state."rotor.w"). Under compare: the rest of the path is one key,
  // a --set path itself (compare.controller.period).
  std::vector<std::string> path_keys(const std::string& path) const {
    std::vector<std::string> keys;
    std::size_t at = 0;
    while (true) {
      if (keys.size() == 1 && keys[0] == "compare") {
        keys.push_back(unquoted(path.substr(at)));
        if (keys.back().empty()) fail("empty key in the path");
        return keys;
      }
      std::string key;
      if (at < path.size() && path[at] == '"') {
        const std::size_t close = path.find('"', at + 1);
        if (close == std::string::npos) fail("a key's opening quote is not closed");
        key = path.substr(at + 1, close - at - 1);
        at = close + 1;
        if (at < path.size() && path[at] != '.') fail("a quote must enclose a whole key");
      } else {
        const std::size_t dot = std::min(path.find('.', at), path.size());
        key = path.substr(at, dot - at);
        if (key.find('"') != std::string::npos) fail("a quote must enclose a whole key");
        at = dot;
      }
      if (key.empty()) fail("empty key in the path");
      keys.push_back(key);
      if (at == path.size()) return keys;
      ++at;  // past the dot
    }
  }

  // "a.b" is a.b; "\"a.b\"" is a.b too, as one quoted key.
  static std::string unquoted(const std::string& key) {
    const bool quoted = key.size() >= 2 && key.front() == '"' && key.back() == '"' &&
                        key.find('"', 1) == key.size() - 1;
    return quoted ? key.substr(1, key.size() - 2) : key;
  }

  // The node keys[i] names under `node`: a list item by index, a mapping's key (added
  // when missing, as is a mapping in place of a null value).
  ParameterNode& child(ParameterNode& node, const std::vector<std::string>& keys,
                       std::size_t i) const {
    const std::string& key = keys[i];
    if (node.is_list()) {
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), index);
      if (ec != std::errc() || end != key.data() + key.size() || index >= node.size()) {
        fail("'" + key + "' is not an index of that list (" + std::to_string(node.size()) +
             " items)");
      }
      return node[index];
    }
    if (node.is_scalar()) fail("'" + keys[i - 1] + "' is a value, not a mapping");
    if (ParameterNode* existing = node.find(key)) return *existing;
    node.insert(key, 0, ParameterNode());
    return *node.find(key);
  }

  // A flow list or mapping as YAML reads it ([-1, -2], {a: 1}), anything else as the
  // scalar it is written as, checked like the file's values when the scenario is read.
  ParameterNode value(const std::string& text) const {
    if (!text.empty() && (text.front() == '[' || text.front() == '{')) {
      return parse_yaml_value(text, file_, assignment_);
    }
    return ParameterNode::scalar(text);
  }

  const std::string& assignment_;
  const std::string& file_;
};

}  // namespace

void apply_override(ParameterNode& root, const std::string& assignment, const std::string& file) {
  Override(assignment, file).apply(root);
}

}  // namespace cosim
