#include "cosim/core/parameter_map.hpp"

#include <cmath>

#include "cosim/core/complex_text.hpp"
#include "cosim/core/error.hpp"

namespace cosim {

std::string yaml_location(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return file + " (--set)";
  return file + ":" + std::to_string(mark.line + 1);
}

ParameterMap::ParameterMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw InputError(location(node_) + ": " + (path_.empty() ? "the document" : path_) +
                     ": expected a mapping of keys to values");
  }
}

std::string ParameterMap::location(const YAML::Node& node) const {
  return yaml_location(file_, node);
}

std::string ParameterMap::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void ParameterMap::fail(std::string_view key, const std::string& reason) const {
  const YAML::Node n = node_[std::string(key)];
  throw InputError((n ? location(n) : location(node_)) + ": " + key_path(key) + ": " + reason);
}

void ParameterMap::fail_here(const std::string& reason) const {
  throw InputError(location(node_) + ": " + (path_.empty() ? "the document" : path_) + ": " +
                   reason);
}

bool ParameterMap::has(std::string_view key) const { return bool(node_[std::string(key)]); }

YAML::Node ParameterMap::required(std::string_view key) {
  known_.emplace(key);
  const YAML::Node n = node_[std::string(key)];
  if (!n || n.IsNull()) fail(key, "missing (required)");
  return n;
}

double ParameterMap::as_number(const YAML::Node& n, std::string_view key) const {
  double value = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, value) || !std::isfinite(value)) {
    fail(key, "expected a finite number, got '" +
                  (n.IsScalar() ? n.Scalar() : "a " + std::string(n.IsMap() ? "mapping" : "list")) +
                  "'");
  }
  return value;
}

double ParameterMap::number(std::string_view key) { return as_number(required(key), key); }

double ParameterMap::positive_number(std::string_view key) {
  const double v = number(key);
  if (!(v > 0.0)) fail(key, "must be > 0 (got " + node_[std::string(key)].Scalar() + ")");
  return v;
}

double ParameterMap::non_negative_number(std::string_view key) {
  const double v = number(key);
  if (!(v >= 0.0)) fail(key, "must be >= 0 (got " + node_[std::string(key)].Scalar() + ")");
  return v;
}

std::optional<double> ParameterMap::optional_number(std::string_view key) {
  known_.emplace(key);
  if (!has(key) || node_[std::string(key)].IsNull()) return std::nullopt;
  return as_number(node_[std::string(key)], key);
}

double ParameterMap::number_or(std::string_view key, double fallback) {
  return optional_number(key).value_or(fallback);
}

std::string ParameterMap::string(std::string_view key) {
  const YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

std::optional<std::string> ParameterMap::optional_string(std::string_view key) {
  known_.emplace(key);
  if (!has(key)) return std::nullopt;
  return string(key);
}

std::vector<double> ParameterMap::numbers(std::string_view key) {
  const YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  std::vector<double> out;
  for (const auto& item : n) out.push_back(as_number(item, key));
  return out;
}

std::vector<std::complex<double>> ParameterMap::complex_numbers(std::string_view key) {
  const YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  std::vector<std::complex<double>> out;
  for (const auto& item : n) {
    const auto value = item.IsScalar() ? parse_complex(item.Scalar()) : std::nullopt;
    if (!value) {
      fail(key, "expected real or complex numbers such as 0.5 or 0.8+0.2j, got '" +
                    (item.IsScalar() ? item.Scalar() : std::string("a nested value")) + "'");
    }
    out.push_back(*value);
  }
  return out;
}

std::vector<std::string> ParameterMap::strings(std::string_view key) {
  const YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list of names");
  std::vector<std::string> out;
  for (const auto& item : n) {
    if (!item.IsScalar()) fail(key, "expected a list of names");
    out.push_back(item.Scalar());
  }
  return out;
}

ParameterMap ParameterMap::map(std::string_view key) {
  return ParameterMap(required(key), file_, key_path(key));
}

std::vector<YAML::Node> ParameterMap::sequence(std::string_view key) {
  const YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list");
  return {n.begin(), n.end()};
}

YAML::Node ParameterMap::node(std::string_view key) { return required(key); }

std::vector<std::string> ParameterMap::keys() {
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    out.push_back(kv.first.Scalar());
    known_.insert(out.back());
  }
  return out;
}

void ParameterMap::reject_unknown_keys() const {
  for (const auto& kv : node_) {
    const std::string& key = kv.first.Scalar();
    if (known_.count(key) != 0) continue;
    std::string known_list;
    for (const auto& k : known_) known_list += (known_list.empty() ? "" : ", ") + k;
    throw InputError(location(kv.first) + ": " + key_path(key) +
                     ": unknown key (known here: " + known_list + ")");
  }
}

}  // namespace cosim
