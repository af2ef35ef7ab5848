#include "cosim/core/name_suggestion.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace cosim {

namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

bool equal_but_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [](char x, char y) { return lower(x) == lower(y); });
}

// The edits a misspelling of `candidate` may have (a short one: see likely_meant).
std::size_t tolerated_edits(std::string_view candidate) { return candidate.size() < 8 ? 1 : 2; }

bool is_misspelling(std::string_view name, std::string_view candidate, std::size_t distance) {
  if (candidate.size() >= 4) return distance <= tolerated_edits(candidate);
  // Two neighbours swapped: the one edit that does not turn a short name into another.
  const auto differ = [&](std::size_t i) { return lower(name[i]) != lower(candidate[i]); };
  if (distance != 1 || name.size() != candidate.size()) return false;
  std::size_t first = 0;
  while (!differ(first)) ++first;
  return first + 1 < name.size() && differ(first + 1) &&
         lower(name[first]) == lower(candidate[first + 1]) &&
         lower(name[first + 1]) == lower(candidate[first]);
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // d[i][j]: the distance between a's first i letters and b's first j, three rows kept.
  const std::size_t n = b.size();
  std::vector<std::size_t> before(n + 1), previous(n + 1), current(n + 1);
  std::iota(previous.begin(), previous.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= n; ++j) {
      const std::size_t substitution = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + substitution});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[n];
}

std::optional<std::string> likely_meant(std::string_view name,
                                        const std::vector<std::string>& candidates) {
  for (const std::string& c : candidates) {
    if (c != name && equal_but_case(c, name)) return c;
  }
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const std::string& c : candidates) {
    if (c == name) continue;
    const std::size_t d = edit_distance(name, c);
    if (is_misspelling(name, c, d) && (!best || d < best_distance)) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace cosim
