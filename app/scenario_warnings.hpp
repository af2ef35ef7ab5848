// What a scenario file says that is odd but not wrong (Scenario::warnings), printed on
// stderr before a command works on it.
#pragma once

#include "cosim/assembly/scenario.hpp"

namespace cosim {

void print_warnings(const Scenario& scenario);

}  // namespace cosim
