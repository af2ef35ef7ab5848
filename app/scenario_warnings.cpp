#include "app/scenario_warnings.hpp"

#include <iostream>

namespace cosim {

void print_warnings(const Scenario& scenario) {
  for (const std::string& w : scenario.warnings) std::cerr << "cosim: warning: " << w << "\n";
}

}  // namespace cosim
