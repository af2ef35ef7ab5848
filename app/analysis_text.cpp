#include "app/analysis_text.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace cosim {

std::string polynomial_text(const nlohmann::json& coefficients, const std::string& variable) {
  const std::size_t n = coefficients.size();
  std::string text;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = coefficients[i];
    const std::size_t power = n - 1 - i;
    if (c == 0.0) continue;
    text += text.empty() ? (c < 0.0 ? "-" : "") : (c < 0.0 ? " - " : " + ");
    const bool unit = std::abs(c) == 1.0 && power > 0;
    if (!unit) text += number_text(std::abs(c)) + (power > 0 ? " " : "");
    if (power > 0) text += variable;
    if (power > 1) text += "^" + std::to_string(power);
  }
  return text.empty() ? "0" : text;
}

std::string roots_text(const nlohmann::json& roots) {
  if (roots.at("re").empty()) return "none";
  std::string text;
  for (std::size_t i = 0; i < roots.at("re").size(); ++i) {
    const double re = roots["re"][i], im = roots["im"][i];
    text += (text.empty() ? "" : ", ") + number_text(re);
    if (im != 0.0) text += (im < 0.0 ? "-" : "+") + number_text(std::abs(im)) + "j";
  }
  return text;
}

}  // namespace cosim
