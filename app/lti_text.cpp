#include "app/lti_text.hpp"

#include <cmath>

#include "cosim/core/text.hpp"

namespace cosim {

std::string polynomial_text(const Eigen::VectorXd& coefficients, const std::string& variable) {
  const Eigen::Index n = coefficients.size();
  std::string text;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double c = coefficients[i];
    const Eigen::Index power = n - 1 - i;
    if (c == 0.0) continue;
    text += text.empty() ? (c < 0.0 ? "-" : "") : (c < 0.0 ? " - " : " + ");
    const bool unit = std::abs(c) == 1.0 && power > 0;
    if (!unit) text += number_text(std::abs(c)) + (power > 0 ? " " : "");
    if (power > 0) text += variable;
    if (power > 1) text += "^" + std::to_string(power);
  }
  return text.empty() ? "0" : text;
}

std::string roots_text(const Roots& roots) {
  if (roots.empty()) return "none";
  std::string text;
  for (const auto& r : roots) text += (text.empty() ? "" : ", ") + number_text(r);
  return text;
}

}  // namespace cosim
