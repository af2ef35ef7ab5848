// The scenario the plugin tests run, in two forms that must give the same trace: with the
// built-in types, and with a plugin in place of the controller or of a component. A speed
// loop: a converter (tau = 0.2 s) drives a rotor (J = 1, b = 2), a PI at T = 0.1 s reads
// the speed, a load step at 1.5 s.
#pragma once

#include <string>

#include "cosim/engine/memory_log.hpp"

namespace cosim::test {

// The PI the plugin `pi_controller` computes from Kp and Ki.
inline constexpr double kKp = 2.0, kKi = 1.0, kPeriod = 0.1;

// The plant's converter as the built-in type, and as the plugin twin `lag` (in the library
// at `library`, which a scenario reads from its own folder when relative).
std::string builtin_converter();
std::string plugin_converter(const std::string& library, const std::string& symbol = "lag");

// The controller section: the PI as a built-in `transfer_function`, and as the plugin
// `pi_controller` (`extra` adds lines to its mapping, each indented by two spaces).
std::string builtin_pi();
std::string plugin_pi(const std::string& library, const std::string& symbol = "pi_controller",
                      const std::string& extra = "");

// The whole scenario with these two entries.
std::string speed_loop(const std::string& converter, const std::string& controller);

// The path of the test plugin library, as cosim's tests build it.
std::string test_plugin();

// Every column of two traces equal with ==: the same doubles, not close ones.
void require_same_trace(const MemoryLog& a, const MemoryLog& b);

}  // namespace cosim::test
