#include "cosim/core/resource_limits.hpp"

#include <charconv>
#include <cmath>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

constexpr std::array<const char*, kLimitCount> kNames{
    "file_bytes",       "yaml_values", "table_points", "model_order",
    "controller_ticks", "log_rows",    "breakpoints",  "compare_variants"};

// The largest limit --limit takes: far above any machine, and still exact in a double.
constexpr double kLargestLimit = 1e15;

}  // namespace

// Each default keeps what it bounds to about 100 MB of memory or a minute of run time on
// one core (docs/scenario-format.md, "Limits", says what was measured).
ResourceLimits::ResourceLimits()
    : values_{16 * 1024 * 1024,  // file_bytes
              1'000'000,         // yaml_values
              100'000,           // table_points
              100,               // model_order
              10'000'000,        // controller_ticks
              1'000'000,         // log_rows
              1'000'000,         // breakpoints
              1'000} {}          // compare_variants

std::optional<std::string> ResourceLimits::excess(Limit which, double count,
                                                  const std::string& what) const {
  if (!(count > static_cast<double>(value(which)))) return std::nullopt;
  return what + ": " + count_text(count) + ", above the limit of " +
         count_text(static_cast<double>(value(which))) + " (raise it with --limit " +
         limit_name(which) + "=N)";
}

const char* limit_name(Limit which) { return kNames[static_cast<std::size_t>(which)]; }

std::vector<std::string> limit_names() { return {kNames.begin(), kNames.end()}; }

void apply_limit(ResourceLimits& limits, const std::string& assignment) {
  const auto fail = [&](const std::string& reason) {
    throw InputError("--limit " + assignment + ": " + reason);
  };
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos) fail("expected NAME=N (limits: " + joined(limit_names()) + ")");
  const std::string name = assignment.substr(0, eq);
  const std::string number = assignment.substr(eq + 1);
  std::size_t index = 0;
  while (index < kLimitCount && name != kNames[index]) ++index;
  if (index == kLimitCount) {
    fail("unknown limit '" + name + "' (limits: " + joined(limit_names()) + ")");
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (error != std::errc() || end != number.data() + number.size() || !(value >= 1.0) ||
      value > kLargestLimit || value != std::floor(value)) {
    fail("the limit must be a whole number from 1 to 1e15, such as 5000000 or 5e6");
  }
  limits.set(static_cast<Limit>(index), static_cast<std::int64_t>(value));
}

}  // namespace cosim
