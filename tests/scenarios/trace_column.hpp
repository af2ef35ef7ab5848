// A trace column by name, for the scenario tests that read the columns after the states
// (u.NAME, y_meas.NAME, log.outputs); fails the test when the trace has none of that name.
#pragma once

#include <catch2/catch.hpp>
#include <span>
#include <string>

#include "cosim/engine/memory_log.hpp"

namespace cosim::test {

inline std::span<const double> column(const MemoryLog& log, const std::string& name) {
  for (std::size_t i = 0; i < log.state_names.size(); ++i) {
    if (log.state_names[i] == name) return log.states[i];
  }
  FAIL("no column " << name);
  return {};
}

}  // namespace cosim::test
