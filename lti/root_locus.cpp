#include "cosim/lti/root_locus.hpp"

#include <cmath>

#include "cosim/core/error.hpp"

namespace cosim {

std::vector<Roots> root_locus(const TransferFunction& L, std::span<const double> gains) {
  if (poly_degree(L.num) > poly_degree(L.den)) {
    throw InputError("root locus: the loop gain is improper (numerator degree " +
                     std::to_string(poly_degree(L.num)) + " above the denominator's " +
                     std::to_string(poly_degree(L.den)) + ")");
  }
  std::vector<Roots> locus;
  locus.reserve(gains.size());
  for (const double k : gains) {
    if (!(k > 0.0) || !std::isfinite(k)) {
      throw InputError("root locus: gain factor " + std::to_string(k) +
                       " is not positive and finite");
    }
    locus.push_back(poly_roots(poly_add(L.den, k * L.num)));
  }
  return locus;
}

}  // namespace cosim
