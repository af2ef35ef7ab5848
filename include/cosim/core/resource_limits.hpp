// What one scenario may ask of the machine. Each limit is checked before the memory or the
// time it bounds is spent: while the file is read, while the scenario is parsed, and when it
// is built, so before any run starts and in `cosim validate` too. A scenario over a limit is
// bad input, refused with the number, the key and the limit; a real run that needs more
// raises the limit on the command line, `cosim run FILE --limit log_rows=5e6`
// (docs/scenario-format.md, "Limits"). The file cannot raise its own limits: a scenario one
// is handed cannot make `validate` take the machine.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cosim {

enum class Limit : std::size_t {
  file_bytes,        // the scenario file's size
  yaml_values,       // scalars, lists and mappings of the document, its aliases expanded
  table_points,      // the points of one table signal
  model_order,       // a polynomial's degree, a model's poles, zeros or states, the plant's states
  controller_ticks,  // the controller's ticks over the run
  log_rows,          // the trace's rows: its log points, or a discrete plant's samples
  breakpoints,       // where the signals stop the integrator: steps, table points, sequence samples
  compare_variants,  // the combinations of a compare: section, each built by validate and run
};

inline constexpr std::size_t kLimitCount = 8;

class ResourceLimits {
 public:
  ResourceLimits();  // the defaults (docs/scenario-format.md, "Limits")

  std::int64_t value(Limit which) const { return values_[static_cast<std::size_t>(which)]; }
  void set(Limit which, std::int64_t value) { values_[static_cast<std::size_t>(which)] = value; }

  // When `count` is above the limit, the reason to refuse it: "WHAT: COUNT, above the limit
  // of LIMIT (raise it with --limit NAME=N)"; nullopt within it. `count` is a double because
  // it is computed from times (duration / period) that may be far beyond any integer.
  std::optional<std::string> excess(Limit which, double count, const std::string& what) const;

 private:
  std::array<std::int64_t, kLimitCount> values_;
};

// The name `--limit` takes ("log_rows"), and every limit's, in the order of Limit.
const char* limit_name(Limit which);
std::vector<std::string> limit_names();

// Applies one `--limit NAME=N` (N a whole number >= 1, such as 5000000 or 5e6); throws
// InputError naming the assignment for an unknown name or a bad number.
void apply_limit(ResourceLimits& limits, const std::string& assignment);

}  // namespace cosim
