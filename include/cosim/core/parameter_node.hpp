// A scenario document as plain values, the form every layer above the file reads: a scalar's
// text, a list, or a mapping of keys in file order, each with the line it came from (0 for a
// value set on the command line with --set). The scenario layer builds it from YAML; the
// component and controller factories read it through ParameterMap, so nothing below the
// scenario layer parses YAML.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cosim {

class ParameterNode {
 public:
  enum class Kind { null, scalar, list, map };

  ParameterNode() = default;  // null, no line
  static ParameterNode null(int line);
  static ParameterNode scalar(std::string text, int line = 0);
  static ParameterNode list(int line = 0);
  static ParameterNode map(int line = 0);

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::null; }
  bool is_scalar() const { return kind_ == Kind::scalar; }
  bool is_list() const { return kind_ == Kind::list; }
  bool is_map() const { return kind_ == Kind::map; }
  // 1-based line in the file; 0 for a value that came from --set.
  int line() const { return line_; }
  // A mapping or list of the file that a --set changed inside (a value replaced or added).
  bool changed_by_override() const { return changed_by_override_; }
  void mark_changed_by_override() { changed_by_override_ = true; }

  // A scalar's text as written (without quotes).
  const std::string& text() const { return text_; }
  // A scalar read as a number the way YAML reads one (1e-3, -2, .inf, .nan); nullopt for
  // anything else, a list or a mapping included.
  std::optional<double> number() const;

  // The items of a list, or the values of a mapping in file order.
  std::size_t size() const { return items_.size(); }
  const ParameterNode& operator[](std::size_t i) const { return items_[i]; }
  ParameterNode& operator[](std::size_t i) { return items_[i]; }
  std::vector<ParameterNode>::const_iterator begin() const { return items_.begin(); }
  std::vector<ParameterNode>::const_iterator end() const { return items_.end(); }

  // A mapping's keys, in file order, and the line each key stands on.
  const std::string& key(std::size_t i) const { return keys_[i]; }
  int key_line(std::size_t i) const { return key_lines_[i]; }
  // The value of a mapping's key; null when this is not a mapping or has no such key.
  const ParameterNode* find(std::string_view key) const;
  ParameterNode* find(std::string_view key);

  // Building: a list item, a mapping entry (the key's line given).
  void push_back(ParameterNode item);
  void insert(std::string key, int key_line, ParameterNode value);

 private:
  Kind kind_ = Kind::null;
  std::string text_;
  std::vector<ParameterNode> items_;  // list items, or mapping values
  std::vector<std::string> keys_;     // mapping keys, parallel to items_
  std::vector<int> key_lines_;
  int line_ = 0;
  bool changed_by_override_ = false;
};

// "file:line", or "file (--set)" for a value from the command line.
std::string parameter_location(const std::string& file, int line);
// The node's location: as above, and "file:line (changed by --set)" for a mapping or list
// of the file that a --set changed, so that an error a --set caused there says so.
std::string parameter_location(const std::string& file, const ParameterNode& node);

}  // namespace cosim
