#include "cosim/lti/discretization_method.hpp"

#include <array>
#include <string>
#include <utility>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

constexpr std::array<std::pair<DiscretizationMethod, std::string_view>, 8> kNames{{
    {DiscretizationMethod::zoh, "zoh"},
    {DiscretizationMethod::foh, "foh"},
    {DiscretizationMethod::impulse, "impulse"},
    {DiscretizationMethod::tustin, "tustin"},
    {DiscretizationMethod::tustin_prewarp, "prewarp"},
    {DiscretizationMethod::forward_euler, "forward_euler"},
    {DiscretizationMethod::backward_euler, "backward_euler"},
    {DiscretizationMethod::matched, "matched"},
}};

}  // namespace

DiscretizationMethod parse_discretization_method(std::string_view name) {
  for (const auto& [method, method_name] : kNames) {
    if (name == method_name) return method;
  }
  std::string valid;
  for (const auto& entry : kNames) {
    if (!valid.empty()) valid += ", ";
    valid += entry.second;
  }
  throw InputError("unknown discretization method '" + std::string(name) + "' (valid: " + valid +
                   ")");
}

std::string_view to_string(DiscretizationMethod method) {
  for (const auto& [m, method_name] : kNames) {
    if (m == method) return method_name;
  }
  throw InputError("to_string: invalid DiscretizationMethod value " +
                   std::to_string(static_cast<int>(method)));
}

}  // namespace cosim
