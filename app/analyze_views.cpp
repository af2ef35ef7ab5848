#include "app/analyze_views.hpp"

namespace cosim {

using nlohmann::json;

std::string loop_file_name(const std::string& name, const std::string& command) {
  if (command.empty()) return name;
  return name.empty() ? command : name + "." + command;
}

std::vector<FigureLoop> figure_loops(const json& analysis) {
  if (!analysis.contains("loop_gains")) {
    if (analysis.at("loop_gain").is_null()) return {};
    return {{"", analysis}};
  }
  std::vector<FigureLoop> loops;
  for (const json& loop : analysis["loop_gains"]) {
    if (!loop.contains("transfer_function")) continue;  // it has a refusal instead
    const std::string name =
        loop_file_name(loop.at("name").get<std::string>(), loop.value("command", std::string()));
    loops.push_back({name.empty() ? "" : "_" + name,
                     {{"scenario", analysis.at("scenario").get<std::string>() +
                                       (name.empty() ? "" : ", loop " + name)},
                      {"loop_gain", loop},
                      {"closed_loop", loop.at("closed_loop_poles")},
                      {"controller", nullptr}}});
  }
  return loops;
}

}  // namespace cosim
