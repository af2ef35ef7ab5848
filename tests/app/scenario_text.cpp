#include "tests/app/scenario_text.hpp"

#include <sstream>
#include <stdexcept>

namespace cosim::test {

std::string replace_line(const std::string& text, const std::string& line,
                         const std::string& replacement) {
  std::istringstream in(text);
  std::string out, current;
  bool found = false;
  while (std::getline(in, current)) {
    if (current == line && !found) {
      found = true;
      if (!replacement.empty()) out += replacement + "\n";
    } else {
      out += current + "\n";
    }
  }
  if (!found) throw std::invalid_argument("no line '" + line + "' in the scenario text");
  return out;
}

int line_of(const std::string& text, const std::string& fragment) {
  std::istringstream in(text);
  std::string current;
  for (int number = 1; std::getline(in, current); ++number) {
    if (current.find(fragment) != std::string::npos) return number;
  }
  throw std::invalid_argument("no line contains '" + fragment + "'");
}

}  // namespace cosim::test
