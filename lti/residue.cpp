#include "cosim/lti/residue.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "cosim/core/error.hpp"
#include "cosim/lti/polynomial_division.hpp"

namespace cosim {
namespace {

using Complex = std::complex<double>;

// MATLAB's `mpoles` tolerance: an m-fold root computed from coefficients is spread over a
// circle of radius ~ eps^(1/m) (1e-8 for m = 2, 6e-6 for m = 3, 1e-4 for m = 4), so the
// copies must be gathered well above that; distinct poles closer than this are merged.
constexpr double kGroupingTolerance = 1e-3;
// Imaginary parts below this (relative) are eigenvalue rounding of a real pole.
constexpr double kRealPoleTolerance = 1e-9;
// Imaginary parts of the rebuilt real polynomials, and leading numerator coefficients, below
// this fraction of the terms they were summed from are rounding noise.
constexpr double kRebuildNoise = 1e-10;

double pole_scale(Complex p) { return std::max(1.0, std::abs(p)); }

// p (descending coefficients) times (x - root).
Eigen::VectorXcd times_linear(const Eigen::VectorXcd& p, Complex root) {
  Eigen::VectorXcd product = Eigen::VectorXcd::Zero(p.size() + 1);
  product.head(p.size()) += p;
  product.tail(p.size()) -= root * p;
  return product;
}

// lead * prod over terms other than `skip` of (x - pole)^multiplicity, times (x - p_skip)^extra.
Eigen::VectorXcd product_of_poles(const std::vector<PoleTerm>& terms, std::size_t skip,
                                  int extra_power_of_skipped, Complex lead) {
  Eigen::VectorXcd p = Eigen::VectorXcd::Constant(1, lead);
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const int power = i == skip ? extra_power_of_skipped : terms[i].multiplicity();
    for (int j = 0; j < power; ++j) p = times_linear(p, terms[i].pole);
  }
  return p;
}

// The first `count` Taylor coefficients of p at x0: p(x0 + t) = sum_l c_l t^l, by repeated
// synthetic division by (x - x0) (each remainder is the next coefficient).
std::vector<Complex> taylor_coefficients(const Eigen::VectorXcd& p, Complex x0, int count) {
  std::vector<Complex> coefficients;
  Eigen::VectorXcd q = p;
  for (int l = 0; l < count; ++l) {
    if (q.size() == 0) {
      coefficients.push_back(0.0);
      continue;
    }
    Eigen::VectorXcd quotient(std::max<Eigen::Index>(q.size() - 1, 0));
    Complex value = 0.0;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      value = value * x0 + q[i];
      if (i < quotient.size()) quotient[i] = value;
    }
    coefficients.push_back(value);
    q = quotient;
  }
  return coefficients;
}

// Roots gathered into poles with multiplicities (residues left empty but sized).
std::vector<PoleTerm> group_roots(const Roots& roots) {
  std::vector<PoleTerm> groups;
  std::vector<bool> used(roots.size(), false);
  for (std::size_t i = 0; i < roots.size(); ++i) {
    if (used[i]) continue;
    Complex sum = 0.0;
    int count = 0;
    for (std::size_t j = i; j < roots.size(); ++j) {
      if (!used[j] && is_same_pole(roots[i], roots[j])) {
        used[j] = true;
        sum += roots[j];
        ++count;
      }
    }
    Complex pole = sum / static_cast<double>(count);
    if (std::abs(pole.imag()) <= kRealPoleTolerance * pole_scale(pole)) pole = pole.real();
    groups.push_back(PoleTerm{pole, std::vector<Complex>(static_cast<std::size_t>(count))});
  }
  std::sort(groups.begin(), groups.end(),
            [](const PoleTerm& x, const PoleTerm& y) { return comes_before(x.pole, y.pole); });
  return groups;
}

Eigen::VectorXd real_part_checked(const Eigen::VectorXcd& p, const Eigen::VectorXd& scale) {
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (std::abs(p[i].imag()) > kRebuildNoise * std::max(scale[i], 1e-300)) {
      throw InputError(
          "residue_inverse: the residues of conjugate poles are not conjugate, so no real "
          "rational function has this expansion");
    }
  }
  return p.real();
}

}  // namespace

bool comes_before(Complex a, Complex b) {
  // Rounded magnitudes make the order stable for poles of equal size such as +-a.
  const auto key = [](Complex p) {
    return std::make_tuple(-std::round(std::abs(p) * 1e9), -p.real(), -p.imag());
  };
  return key(a) < key(b);
}

bool is_same_pole(Complex a, Complex b) {
  return std::abs(a - b) <= kGroupingTolerance * pole_scale(a);
}

PartialFractions residue(const Eigen::VectorXd& b, const Eigen::VectorXd& a) {
  const Eigen::VectorXd den = poly_trim(a);
  if (den.size() == 1 && den[0] == 0.0) {
    throw InputError("residue: the denominator is the zero polynomial");
  }
  return residue(b, poly_roots(den), den[0]);
}

PartialFractions residue(const Eigen::VectorXd& b, const Roots& denominator_roots,
                         double denominator_lead) {
  if (denominator_lead == 0.0 || !std::isfinite(denominator_lead)) {
    throw InputError("residue: the denominator's leading coefficient must be finite and nonzero");
  }
  const Eigen::VectorXd num = poly_trim(b);
  PartialFractions fractions{group_roots(denominator_roots), Eigen::VectorXd(0)};
  const Eigen::VectorXcd numerator = num.cast<Complex>();
  for (std::size_t i = 0; i < fractions.terms.size(); ++i) {
    PoleTerm& term = fractions.terms[i];
    const int m = term.multiplicity();
    // Power series of b / a_p at p: the order m - j coefficient is r_j.
    const std::vector<Complex> beta = taylor_coefficients(numerator, term.pole, m);
    const std::vector<Complex> alpha = taylor_coefficients(
        product_of_poles(fractions.terms, i, 0, denominator_lead), term.pole, m);
    std::vector<Complex> gamma(static_cast<std::size_t>(m));
    for (std::size_t l = 0; l < gamma.size(); ++l) {
      Complex sum = beta[l];
      for (std::size_t q = 1; q <= l; ++q) sum -= alpha[q] * gamma[l - q];
      gamma[l] = sum / alpha[0];
    }
    const bool real_pole = term.pole.imag() == 0.0;
    for (int j = 1; j <= m; ++j) {
      const Complex r = gamma[static_cast<std::size_t>(m - j)];
      term.residues[static_cast<std::size_t>(j - 1)] = real_pole ? Complex(r.real()) : r;
    }
  }
  if (num.size() > static_cast<Eigen::Index>(denominator_roots.size())) {
    fractions.direct =
        poly_divide(num, denominator_lead * poly_from_roots(denominator_roots)).quotient;
  }
  return fractions;
}

RationalFunction residue_inverse(const PartialFractions& fractions) {
  Roots all_poles;
  for (const PoleTerm& term : fractions.terms) {
    all_poles.insert(all_poles.end(), static_cast<std::size_t>(term.multiplicity()), term.pole);
  }
  const Eigen::VectorXd den = poly_from_roots(all_poles);
  const Eigen::Index size = std::max<Eigen::Index>(den.size() - 1, 0) + fractions.direct.size();
  Eigen::VectorXcd num = Eigen::VectorXcd::Zero(std::max<Eigen::Index>(size, 1));
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(num.size());
  const auto accumulate = [&](const Eigen::VectorXcd& contribution) {
    num.tail(contribution.size()) += contribution;
    scale.tail(contribution.size()) += contribution.cwiseAbs();
  };
  for (std::size_t i = 0; i < fractions.terms.size(); ++i) {
    const PoleTerm& term = fractions.terms[i];
    for (int j = 1; j <= term.multiplicity(); ++j) {
      // r_j / (x - p)^j over the common denominator: r_j (x - p)^(m - j) prod_other.
      accumulate(term.residues[static_cast<std::size_t>(j - 1)] *
                 product_of_poles(fractions.terms, i, term.multiplicity() - j, 1.0));
    }
  }
  if (fractions.direct.size() > 0) {
    Eigen::VectorXcd direct_times_den = Eigen::VectorXcd::Zero(num.size());
    for (Eigen::Index i = 0; i < fractions.direct.size(); ++i) {
      direct_times_den.segment(i, den.size()) += fractions.direct[i] * den.cast<Complex>();
    }
    accumulate(direct_times_den);
  }
  const Eigen::VectorXd real_num = real_part_checked(num, scale);
  return RationalFunction{poly_trim_relative(real_num, scale, kRebuildNoise), den};
}

Complex evaluate(const PartialFractions& fractions, Complex x) {
  Complex value = poly_evaluate(fractions.direct, x);
  for (const PoleTerm& term : fractions.terms) {
    for (int j = 1; j <= term.multiplicity(); ++j) {
      value += term.residues[static_cast<std::size_t>(j - 1)] /
               std::pow(x - term.pole, static_cast<double>(j));
    }
  }
  return value;
}

}  // namespace cosim
