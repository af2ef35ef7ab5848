// format_response: the one-line formula of a ModalResponse (declared in modal_response.hpp).
#include <cmath>
#include <cstdio>
#include <string>

#include "cosim/lti/modal_response.hpp"

namespace cosim {
namespace {

// 4 decimals: enough to tell 0.8660 from 0.8661 in a printed formula; the numbers themselves
// stay available in full precision in the ModalResponse.
std::string fixed4(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4f", x);
  std::string s = buffer;
  if (s == "-0.0000") s = "0.0000";
  return s;
}

// Coefficients drop trailing zeros so exact values read as 8, 1, 0.5.
std::string coefficient_text(double magnitude) {
  std::string s = fixed4(magnitude);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string k_power_text(int power) {
  if (power == 0) return "";
  return power == 1 ? "k" : "k^" + std::to_string(power);
}

// "c * k^j * base^k" pieces after the coefficient, joined by " * "; empty for a constant.
std::string real_mode_factors(double pole, int power) {
  const std::string base = fixed4(pole);
  std::string factors = k_power_text(power);
  if (base == "1.0000") return factors;
  const std::string exponential = (pole < 0 ? "(" + base + ")" : base) + "^k";
  const std::string pretty = base == "-1.0000" ? "(-1)^k" : exponential;
  return factors.empty() ? pretty : factors + " * " + pretty;
}

class FormulaBuilder {
 public:
  // A signed term: " - 8" or " + 8.0415 * 0.8660^k"; dropped when it rounds to 0.
  void add(double coefficient, const std::string& factors) {
    const std::string magnitude = coefficient_text(std::abs(coefficient));
    if (magnitude == "0") return;
    const bool negative = coefficient < 0.0;
    if (text_.empty()) {
      text_ = negative ? "-" : "";
    } else {
      text_ += negative ? " - " : " + ";
    }
    text_ += factors.empty() ? magnitude : magnitude + " * " + factors;
  }

  // A conjugate pair c p^k + conj(c) conj(p)^k = k^j r^k (A cos(theta k) + B sin(theta k))
  // with A = 2 Re c, B = -2 Im c.
  void add_pair(const Mode& upper) {
    const double a = 2.0 * upper.coefficient.real();
    const double b = -2.0 * upper.coefficient.imag();
    const std::string theta = fixed4(std::arg(upper.pole));
    std::string inner;
    for (const auto& [value, function] : {std::pair{a, "cos"}, std::pair{b, "sin"}}) {
      const std::string magnitude = coefficient_text(std::abs(value));
      if (magnitude == "0") continue;
      inner += inner.empty() ? (value < 0 ? "-" : "") : (value < 0 ? " - " : " + ");
      inner += magnitude + " * " + function + "(" + theta + " k)";
    }
    if (inner.empty()) return;
    std::string factors = k_power_text(upper.k_power);
    const std::string radius = fixed4(std::abs(upper.pole));
    if (radius != "1.0000") factors += (factors.empty() ? "" : " * ") + radius + "^k";
    text_ += text_.empty() ? "" : " + ";
    text_ += (factors.empty() ? "" : factors + " * ") + "(" + inner + ")";
  }

  std::string text() const { return text_.empty() ? "0" : text_; }

 private:
  std::string text_;
};

void add_modes(FormulaBuilder& formula, const ModalResponse& response, ModeOrigin origin) {
  for (const Mode& mode : response.modes) {
    if (mode.origin != origin) continue;
    if (mode.pole.imag() == 0.0) {
      formula.add(mode.coefficient.real(), real_mode_factors(mode.pole.real(), mode.k_power));
    } else if (mode.pole.imag() > 0.0) {
      formula.add_pair(mode);  // its conjugate partner is printed with it
    }
  }
}

}  // namespace

std::string format_response(const ModalResponse& response, const std::string& output_name) {
  FormulaBuilder formula;
  add_modes(formula, response, ModeOrigin::system);
  for (const DelayedImpulse& impulse : response.impulses) {
    formula.add(impulse.coefficient, impulse.delay == 0
                                         ? "delta(k)"
                                         : "delta(k - " + std::to_string(impulse.delay) + ")");
  }
  add_modes(formula, response, ModeOrigin::system_and_input);
  add_modes(formula, response, ModeOrigin::input);
  return output_name + "(k) = " + formula.text();
}

}  // namespace cosim
