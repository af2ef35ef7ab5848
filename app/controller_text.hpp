// A controller's description (summary.json's `controller`) as the lines `cosim run` prints:
// its type and period, then its gains and design in 6 significant digits, so that the run
// says what it computed in a form a reader takes in at a glance. Generic over the types:
// every key of the description is shown, nested mappings on lines of their own.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

namespace cosim {

// A value of a description in a line: numbers in 6 digits, lists in brackets, roots
// ({re, im}) as complex numbers, mappings as {key = value, ...}.
std::string description_value_text(const nlohmann::json& value);
// A mapping's entries in a line: "key = value, ...".
std::string description_entries_text(const nlohmann::json& mapping);

// Whether a list of loops' descriptions (a `loops` list) nests: one loop's reference is
// another's output, so that "outer loops first" says something.
bool loops_nest(const nlohmann::json& loops);

// "controller  pid, period 0.01 s: Kd = 0.5, Ki = 2, Kp = 10" and, for the design, the
// closed-loop poles and each loop of several controllers, lines indented under it.
void print_controller_text(std::ostream& out, const nlohmann::json& controller);

}  // namespace cosim
