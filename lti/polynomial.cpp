#include "cosim/lti/polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

// Roots closer to the real axis than this (relative to their size) are taken as real, and a
// complex pair must match to this: far above eigenvalue rounding, far below design resolution.
constexpr double kConjugateTolerance = 1e-9;

bool is_real_root(std::complex<double> r) {
  return std::abs(r.imag()) <= kConjugateTolerance * std::max(1.0, std::abs(r));
}

}  // namespace

RootPairing pair_conjugates(const Roots& roots) {
  RootPairing pairing;
  std::vector<bool> used(roots.size(), false);
  for (std::size_t i = 0; i < roots.size(); ++i) {
    if (is_real_root(roots[i])) {
      used[i] = true;
      pairing.real_roots.push_back(roots[i].real());
    }
  }
  for (std::size_t i = 0; i < roots.size(); ++i) {
    if (used[i] || roots[i].imag() < 0.0) continue;
    // Closest unused lower-half root to conj(roots[i]), within tolerance.
    std::optional<std::size_t> partner;
    double best_distance = kConjugateTolerance * std::max(1.0, std::abs(roots[i]));
    for (std::size_t j = 0; j < roots.size(); ++j) {
      if (used[j] || roots[j].imag() > 0.0) continue;
      const double distance = std::abs(roots[j] - std::conj(roots[i]));
      if (distance <= best_distance) {
        best_distance = distance;
        partner = j;
      }
    }
    if (!partner) break;
    used[i] = true;
    used[*partner] = true;
    pairing.upper_pair_members.push_back(roots[i]);
  }
  for (std::size_t i = 0; i < roots.size() && !pairing.unpaired; ++i) {
    if (!used[i]) pairing.unpaired = roots[i];
  }
  return pairing;
}

Eigen::VectorXd poly_trim(const Eigen::VectorXd& p) {
  Eigen::Index first = 0;
  while (first < p.size() && p[first] == 0.0) ++first;
  if (first == p.size()) return Eigen::VectorXd::Zero(1);
  return p.tail(p.size() - first);
}

Eigen::VectorXd poly_trim_relative(const Eigen::VectorXd& p, const Eigen::VectorXd& scale,
                                   double relative_tol) {
  if (scale.size() != p.size()) {
    throw InputError("poly_trim_relative: scale has " + std::to_string(scale.size()) +
                     " entries but the polynomial has " + std::to_string(p.size()));
  }
  Eigen::Index first = 0;
  while (first < p.size() && std::abs(p[first]) <= relative_tol * std::abs(scale[first])) {
    ++first;
  }
  if (first == p.size()) return Eigen::VectorXd::Zero(1);
  return p.tail(p.size() - first);
}

Eigen::Index poly_degree(const Eigen::VectorXd& p) { return poly_trim(p).size() - 1; }

Eigen::VectorXd poly_multiply(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd product = Eigen::VectorXd::Zero(a.size() + b.size() - 1);
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    product.segment(i, b.size()) += a[i] * b;
  }
  return poly_trim(product);
}

Eigen::VectorXd poly_add(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::Index n = std::max(a.size(), b.size());
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(n);
  sum.tail(a.size()) += a;
  sum.tail(b.size()) += b;
  return poly_trim(sum);
}

std::complex<double> poly_evaluate(const Eigen::VectorXd& p, std::complex<double> x) {
  std::complex<double> value = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) value = value * x + p[i];
  return value;
}

Roots poly_roots(const Eigen::VectorXd& p) {
  Eigen::VectorXd q = poly_trim(p);
  if (q.size() == 1 && q[0] == 0.0) {
    throw InputError("poly_roots: the zero polynomial has no finite set of roots");
  }
  // Exact zero trailing coefficients are roots at 0; take them out exactly.
  Eigen::Index n = q.size() - 1;
  Eigen::Index zero_roots = 0;
  while (n > 0 && q[n] == 0.0) {
    --n;
    ++zero_roots;
  }
  Roots roots(static_cast<std::size_t>(zero_roots), 0.0);
  if (n == 0) return roots;
  // Scale x = alpha y so the roots of the companion polynomial are near unit size; Eigen's
  // eigensolver does not balance, and polynomials such as s^2 + 1535 s + 1.25e6 would lose
  // digits otherwise.
  const double alpha = std::pow(std::abs(q[n] / q[0]), 1.0 / static_cast<double>(n));
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    companion(0, i) = -q[i + 1] / (q[0] * std::pow(alpha, static_cast<double>(i + 1)));
  }
  companion.diagonal(-1).setOnes();
  const Eigen::VectorXcd eigenvalues =
      Eigen::EigenSolver<Eigen::MatrixXd>(companion, false).eigenvalues();
  for (Eigen::Index i = 0; i < n; ++i) roots.push_back(alpha * eigenvalues[i]);
  return roots;
}

bool is_conjugate_closed(const Roots& roots) { return !pair_conjugates(roots).unpaired; }

Eigen::VectorXd poly_from_roots(const Roots& roots) {
  const RootPairing pairing = pair_conjugates(roots);
  if (pairing.unpaired) {
    throw InputError("poly_from_roots: root (" + std::to_string(pairing.unpaired->real()) + ", " +
                     std::to_string(pairing.unpaired->imag()) +
                     "i) has no complex-conjugate partner, so no real polynomial has these roots");
  }
  Eigen::VectorXd p = Eigen::VectorXd::Ones(1);
  for (const double r : pairing.real_roots) p = poly_multiply(p, Eigen::Vector2d(1.0, -r));
  for (const std::complex<double> r : pairing.upper_pair_members) {
    p = poly_multiply(p, Eigen::Vector3d(1.0, -2.0 * r.real(), std::norm(r)));
  }
  return p;
}

}  // namespace cosim
