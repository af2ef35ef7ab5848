// Poles or zeros as the summaries write them: {re: [...], im: [...]}, in their order.
#pragma once

#include <nlohmann/json.hpp>

#include "cosim/lti/transfer_function.hpp"

namespace cosim {

inline nlohmann::json roots_json(const Roots& roots) {
  nlohmann::json re = nlohmann::json::array(), im = nlohmann::json::array();
  for (const std::complex<double>& z : roots) {
    re.push_back(z.real());
    im.push_back(z.imag());
  }
  return {{"re", re}, {"im", im}};
}

}  // namespace cosim
