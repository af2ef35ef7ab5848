// The variants of `cosim compare`: every combination of the values a scenario's
// `compare:` section lists, in file order (the last key varies fastest), each as the
// `--set` assignments that make it, plus the analog baseline when the controller is a
// continuous one and no listed variant already runs it.
#pragma once

#include <string>
#include <vector>

#include "cosim/assembly/scenario.hpp"

namespace cosim {

struct CompareVariant {
  std::string label;                     // "method=tustin period=0.05", or "analog baseline"
  std::string folder;                    // label made safe as a folder name
  std::vector<std::string> assignments;  // key.path=value
};

std::vector<CompareVariant> compare_variants(const Scenario& scenario);

}  // namespace cosim
