// Reads one mapping of a scenario (a ParameterNode), remembering which keys were asked for,
// so that unknown keys, wrong types and out-of-range values are reported with the file,
// the line and the full key path: "antenna.yaml:12: controller.period: must be > 0". A
// required key that is missing while a key not read yet looks like it is reported as that
// key mistyped: "unknown key 'kp' (did you mean 'Kp'?)" (core/name_suggestion.hpp).
// Component and controller factories, built in or written outside the project, read their
// parameters through it.
#pragma once

#include <complex>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/core/parameter_node.hpp"
#include "cosim/core/resource_limits.hpp"

namespace cosim {

class ParameterMap {
 public:
  // `path` is the key path of this map ("" for the document root); `limits` bound what its
  // values may ask for (a polynomial's order, a table's points) and pass to the maps read
  // from it. Throws InputError when the node is not a mapping.
  ParameterMap(ParameterNode node, std::string file, std::string path,
               ResourceLimits limits = ResourceLimits());

  // The key is written with a value: `delay: ~` (or `delay:`) says nothing, as if absent.
  bool has(std::string_view key) const;
  // Marks an optional key as known without reading it (its reader is elsewhere).
  void allow(std::string_view key) { known_.emplace(key); }
  double number(std::string_view key);
  double positive_number(std::string_view key);
  double non_negative_number(std::string_view key);
  double number_in(std::string_view key, double low, double high);  // low <= value <= high
  std::optional<double> optional_number(std::string_view key);
  double number_or(std::string_view key, double fallback);
  // A whole number >= 0 that a double holds exactly (a seed), or fallback when absent.
  std::uint64_t whole_number_or(std::string_view key, std::uint64_t fallback);
  std::string string(std::string_view key);
  std::optional<std::string> optional_string(std::string_view key);
  std::vector<double> numbers(std::string_view key);
  // Real or complex items: 0.5, "0.8+0.2j" (core/complex_text.hpp).
  std::vector<std::complex<double>> complex_numbers(std::string_view key);
  std::vector<std::string> strings(std::string_view key);
  ParameterMap map(std::string_view key);
  std::vector<ParameterNode> sequence(std::string_view key);
  // The raw node of a key (marked as known), for values of several shapes.
  const ParameterNode& node(std::string_view key);
  // Every key of the map in file order, all marked as known (for maps of names).
  std::vector<std::string> keys();
  // The whole mapping as read, for a reader that takes it as one value (a plugin).
  const ParameterNode& root() const { return *node_; }

  // Throws InputError for a key that no accessor asked for, with the known key it likely
  // misspells ("unknown key 'perod' (did you mean 'period'?)"), else the known keys.
  void reject_unknown_keys() const;

  // "file:line: path.key: reason", as an InputError.
  [[noreturn]] void fail(std::string_view key, const std::string& reason) const;
  [[noreturn]] void fail_here(const std::string& reason) const;

  const std::string& file() const { return file_; }
  const ResourceLimits& limits() const { return limits_; }
  // Fails at `key` when `count` is above the limit (ResourceLimits::excess says how).
  void require_within(std::string_view key, Limit which, double count,
                      const std::string& what) const;
  std::string key_path(std::string_view key) const;
  std::string location(const ParameterNode& node) const;

 private:
  const ParameterNode& required(std::string_view key);
  void reject_misspelling_of(std::string_view key) const;
  [[noreturn]] void fail_unknown(std::size_t index, const std::string& hint) const;
  double as_number(const ParameterNode& node, std::string_view key) const;

  std::shared_ptr<const ParameterNode> node_;  // shared: copies of a map are cheap
  std::string file_;
  std::string path_;
  ResourceLimits limits_;
  std::set<std::string, std::less<>> known_;
};

}  // namespace cosim
