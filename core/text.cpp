#include "cosim/core/text.hpp"

#include <charconv>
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

std::string exact_number_text(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return {buffer, result.ptr};
}

std::string time_text(double t_s) {
  std::ostringstream s;
  s << std::setprecision(9) << t_s + 0.0;
  return s.str();
}

std::string number_text(std::complex<double> c) {
  if (c.imag() == 0.0) return number_text(c.real());
  return number_text(c.real()) + (c.imag() < 0.0 ? "-" : "+") + number_text(std::abs(c.imag())) +
         "j";
}

}  // namespace cosim
