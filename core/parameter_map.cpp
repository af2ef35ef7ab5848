#include "cosim/core/parameter_map.hpp"

#include <cmath>

#include "cosim/core/complex_text.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/name_suggestion.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

std::string shape(const ParameterNode& n) {
  if (n.is_scalar()) return n.text();
  return "a " + std::string(n.is_map() ? "mapping" : "list");
}

}  // namespace

ParameterMap::ParameterMap(ParameterNode node, std::string file, std::string path,
                           ResourceLimits limits)
    : node_(std::make_shared<const ParameterNode>(std::move(node))),
      file_(std::move(file)),
      path_(std::move(path)),
      limits_(limits) {
  if (!node_->is_map()) {
    throw InputError(location(*node_) + ": " + (path_.empty() ? "the document" : path_) +
                     ": expected a mapping of keys to values");
  }
}

std::string ParameterMap::location(const ParameterNode& node) const {
  return parameter_location(file_, node);
}

std::string ParameterMap::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void ParameterMap::fail(std::string_view key, const std::string& reason) const {
  const ParameterNode* n = node_->find(key);
  throw InputError(location(n ? *n : *node_) + ": " + key_path(key) + ": " + reason);
}

void ParameterMap::fail_here(const std::string& reason) const {
  throw InputError(location(*node_) + ": " + (path_.empty() ? "the document" : path_) + ": " +
                   reason);
}

bool ParameterMap::has(std::string_view key) const {
  const ParameterNode* n = node_->find(key);
  return n != nullptr && !n->is_null();
}

void ParameterMap::require_within(std::string_view key, Limit which, double count,
                                  const std::string& what) const {
  if (const std::optional<std::string> why = limits_.excess(which, count, what)) fail(key, *why);
}

const ParameterNode& ParameterMap::required(std::string_view key) {
  known_.emplace(key);
  const ParameterNode* n = node_->find(key);
  if (n == nullptr) reject_misspelling_of(key);
  if (n == nullptr) fail(key, "missing (required)");
  if (n->is_null()) fail(key, "has no value (required)");
  return *n;
}

// A key not asked for yet that looks like the missing `key` is most likely it mistyped:
// "unknown key 'kp' (did you mean 'Kp'?)" names the mistake, "Kp: missing" would not.
void ParameterMap::reject_misspelling_of(std::string_view key) const {
  const std::vector<std::string> wanted{std::string(key)};
  for (std::size_t i = 0; i < node_->size(); ++i) {
    const std::string& written = node_->key(i);
    if (known_.count(written) == 0 && likely_meant(written, wanted)) {
      fail_unknown(i, "did you mean '" + std::string(key) + "'?");
    }
  }
}

void ParameterMap::fail_unknown(std::size_t index, const std::string& hint) const {
  const std::string& key = node_->key(index);
  throw InputError(parameter_location(file_, node_->key_line(index)) + ": " + key_path(key) +
                   ": unknown key '" + key + "' (" + hint + ")");
}

double ParameterMap::as_number(const ParameterNode& n, std::string_view key) const {
  const std::optional<double> value = n.number();
  if (!value || !std::isfinite(*value)) {
    fail(key, "expected a finite number, got '" + shape(n) + "'");
  }
  return *value;
}

double ParameterMap::number(std::string_view key) { return as_number(required(key), key); }

double ParameterMap::positive_number(std::string_view key) {
  const double v = number(key);
  if (!(v > 0.0)) fail(key, "must be > 0 (got " + node_->find(key)->text() + ")");
  return v;
}

double ParameterMap::non_negative_number(std::string_view key) {
  const double v = number(key);
  if (!(v >= 0.0)) fail(key, "must be >= 0 (got " + node_->find(key)->text() + ")");
  return v;
}

double ParameterMap::number_in(std::string_view key, double low, double high) {
  const double v = number(key);
  if (!(v >= low && v <= high)) {
    fail(key, "must be in [" + number_text(low) + ", " + number_text(high) + "] (got " +
                  number_text(v) + ")");
  }
  return v;
}

std::optional<double> ParameterMap::optional_number(std::string_view key) {
  known_.emplace(key);
  const ParameterNode* n = node_->find(key);
  if (n == nullptr || n->is_null()) return std::nullopt;
  return as_number(*n, key);
}

double ParameterMap::number_or(std::string_view key, double fallback) {
  return optional_number(key).value_or(fallback);
}

std::uint64_t ParameterMap::whole_number_or(std::string_view key, std::uint64_t fallback) {
  const std::optional<double> v = optional_number(key);
  if (!v) return fallback;
  // 2^64 and beyond do not convert; below it a double that is whole converts exactly.
  if (!(*v >= 0.0 && *v < 18446744073709551616.0) || *v != std::floor(*v)) {
    fail(key, "must be a whole number >= 0");
  }
  return static_cast<std::uint64_t>(*v);
}

std::string ParameterMap::string(std::string_view key) {
  const ParameterNode& n = required(key);
  if (!n.is_scalar()) fail(key, "expected a string");
  return n.text();
}

std::optional<std::string> ParameterMap::optional_string(std::string_view key) {
  known_.emplace(key);
  if (!has(key)) return std::nullopt;
  return string(key);
}

std::vector<double> ParameterMap::numbers(std::string_view key) {
  const ParameterNode& n = required(key);
  if (!n.is_list()) fail(key, "expected a list of numbers");
  std::vector<double> out;
  for (const auto& item : n) out.push_back(as_number(item, key));
  return out;
}

std::vector<std::complex<double>> ParameterMap::complex_numbers(std::string_view key) {
  const ParameterNode& n = required(key);
  if (!n.is_list()) fail(key, "expected a list of numbers");
  std::vector<std::complex<double>> out;
  for (const auto& item : n) {
    const auto value = item.is_scalar() ? parse_complex(item.text()) : std::nullopt;
    if (!value) {
      fail(key, "expected real or complex numbers such as 0.5 or 0.8+0.2j, got '" +
                    (item.is_scalar() ? item.text() : std::string("a nested value")) + "'");
    }
    out.push_back(*value);
  }
  return out;
}

std::vector<std::string> ParameterMap::strings(std::string_view key) {
  const ParameterNode& n = required(key);
  if (!n.is_list()) fail(key, "expected a list of names");
  std::vector<std::string> out;
  for (const auto& item : n) {
    if (!item.is_scalar()) fail(key, "expected a list of names");
    out.push_back(item.text());
  }
  return out;
}

ParameterMap ParameterMap::map(std::string_view key) {
  return ParameterMap(required(key), file_, key_path(key), limits_);
}

std::vector<ParameterNode> ParameterMap::sequence(std::string_view key) {
  const ParameterNode& n = required(key);
  if (!n.is_list()) fail(key, "expected a list");
  return {n.begin(), n.end()};
}

const ParameterNode& ParameterMap::node(std::string_view key) { return required(key); }

std::vector<std::string> ParameterMap::keys() {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node_->size(); ++i) {
    out.push_back(node_->key(i));
    known_.insert(out.back());
  }
  return out;
}

void ParameterMap::reject_unknown_keys() const {
  const std::vector<std::string> known(known_.begin(), known_.end());
  for (std::size_t i = 0; i < node_->size(); ++i) {
    if (known_.count(node_->key(i)) != 0) continue;
    const std::optional<std::string> meant = likely_meant(node_->key(i), known);
    fail_unknown(i, meant ? "did you mean '" + *meant + "'?" : "known here: " + joined(known));
  }
}

}  // namespace cosim
