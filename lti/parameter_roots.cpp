#include "cosim/lti/parameter_roots.hpp"

#include "cosim/core/complex_text.hpp"
#include "cosim/lti/polynomial.hpp"

namespace cosim {

Roots conjugate_closed_roots(ParameterMap& p, std::string_view key) {
  const Roots roots = p.complex_numbers(key);
  if (const auto lone = pair_conjugates(roots).unpaired) {
    p.fail(key, complex_text(*lone) + " has no conjugate " + complex_text(std::conj(*lone)) +
                    " in the list: complex values come in conjugate pairs");
  }
  return roots;
}

}  // namespace cosim
