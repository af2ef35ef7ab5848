// Partial-fraction expansion of a rational function b(x)/a(x), like MATLAB's `residue`:
//   b(x)/a(x) = sum over poles p of sum_{j=1..m} r_j / (x - p)^j  +  k(x),
// with each repeated pole p listed once with its multiplicity m and its residues in the
// order of increasing power j (MATLAB lists the pole m times with the same order).
// How it is computed (and what it promises):
//  - poles are the roots of a (or given), grouped: roots closer than 1e-3 relative
//    (|p - q| <= 1e-3 max(1, |p|), MATLAB's `mpoles` tolerance) are one pole of the
//    group's multiplicity, placed at the group's mean (the mean of the m perturbed copies
//    of an m-fold root is far more accurate than any one of them);
//  - residues by DERIVATIVES: r_j is the Taylor coefficient of order m - j at p of
//    b(x) / a_p(x), where a_p = a / (x - p)^m is the deflated denominator built from the
//    other grouped poles (no division by a computed polynomial, no linear system);
//  - the direct term k by polynomial division (empty when b/a is strictly proper);
//  - poles with |Im p| <= 1e-9 max(1, |p|) are real and get real residues; groups are
//    ordered by decreasing |p|, then decreasing Re p, then decreasing Im p.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "cosim/lti/polynomial.hpp"

namespace cosim {

struct PoleTerm {
  std::complex<double> pole;
  std::vector<std::complex<double>> residues;  // residues[j - 1] multiplies 1/(x - pole)^j

  int multiplicity() const { return static_cast<int>(residues.size()); }
};

struct PartialFractions {
  std::vector<PoleTerm> terms;
  Eigen::VectorXd direct;  // k(x), descending powers; size 0 when b/a is strictly proper
};

// Throws InputError for a zero denominator; a constant denominator gives only a direct term.
PartialFractions residue(const Eigen::VectorXd& b, const Eigen::VectorXd& a);

// The same for a denominator given as lead * prod (x - root): roots known exactly (an
// input's poles) are not lost to re-rooting a product polynomial.
PartialFractions residue(const Eigen::VectorXd& b, const Roots& denominator_roots,
                         double denominator_lead);

// The inverse of residue: b and a with a monic. Throws InputError when the poles are not
// conjugate-closed or the residues of conjugate poles are not conjugate (no real b/a).
struct RationalFunction {
  Eigen::VectorXd num;
  Eigen::VectorXd den;
};
RationalFunction residue_inverse(const PartialFractions& fractions);

// True when two computed poles are one pole under the grouping tolerance above.
bool is_same_pole(std::complex<double> a, std::complex<double> b);

// The order of poles in an expansion: decreasing |p| (rounded to 1e-9 so that +-a tie),
// then decreasing Re p, then decreasing Im p.
bool comes_before(std::complex<double> a, std::complex<double> b);

// The expansion evaluated at x (not at a pole).
std::complex<double> evaluate(const PartialFractions& fractions, std::complex<double> x);

}  // namespace cosim
