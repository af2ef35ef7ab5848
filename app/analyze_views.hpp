// The loops `cosim analyze --plot` draws, as analysis.json gives them: the scenario's loop,
// or, when the loop is analysed lifted (several controllers, or one with several
// commands), each loop that has a gain, broken at its own command (docs/analyze.md "Each
// loop of a cascade"). A lifted loop's files and figures carry its name: bode_speed.csv,
// pole_zero_speed.png.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cosim {

// The name a lifted loop's files carry: its controller's; NAME.INPUT when broken at one of
// several commands (INPUT alone for the single controller:, which has no name).
std::string loop_file_name(const std::string& name, const std::string& command);

struct FigureLoop {
  std::string suffix;  // of its file names: "" for the scenario's loop, "_NAME" for a lifted one
  // What its figures read, with the keys of analysis.json: scenario, loop_gain, closed_loop
  // (re, im: a lifted loop's own, the roots of 1 + L = 0 over its period) and controller.
  nlohmann::json analysis;
};

// Every loop analysis.json has a gain for; none when it has none.
std::vector<FigureLoop> figure_loops(const nlohmann::json& analysis);

}  // namespace cosim
