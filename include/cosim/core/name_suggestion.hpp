// The name a mistyped one most likely meant, for "unknown key 'kp' (did you mean 'Kp'?)":
// a scenario's keys and the command's subcommands are short names from a small set.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cosim {

// Edits (insertions, deletions, substitutions, swaps of two neighbours) that turn `a` into
// `b`, letters compared without case: the optimal string alignment distance.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate `name` likely misspells: one equal to it but for case first, else the
// nearest within one edit (two for a candidate of 8 letters or more). A candidate of fewer
// than 4 letters only by case or two neighbours swapped (rnu for run), since any other
// edit turns a short name into its neighbour (Kd into Kp, x1 into x2). Ties go to the
// earlier candidate; nullopt when none is near.
std::optional<std::string> likely_meant(std::string_view name,
                                        const std::vector<std::string>& candidates);

}  // namespace cosim
