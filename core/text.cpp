#include "cosim/core/text.hpp"

#include <iomanip>
#include <sstream>

namespace cosim {

std::string joined(const std::vector<std::string>& names, std::string_view separator) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += separator;
    out += n;
  }
  return out;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v + 0.0;  // + 0.0: -0 prints as 0
  return s.str();
}

}  // namespace cosim
