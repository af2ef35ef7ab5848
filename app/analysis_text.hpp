// How the analyses print numbers, polynomials and roots on the terminal: 6 significant
// digits, descending powers, roots as "re" or "re+imj".
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include "cosim/core/text.hpp"

namespace cosim {

// "2 s^2 - 3 s + 1" from coefficients in descending powers of `variable`, zero terms
// skipped ("0" when every coefficient is 0).
std::string polynomial_text(const nlohmann::json& coefficients, const std::string& variable);
// "-1, 0.5+0.2j, 0.5-0.2j" from {"re": [...], "im": [...]} (app/lti_json.hpp); "none" when empty.
std::string roots_text(const nlohmann::json& roots);

}  // namespace cosim
