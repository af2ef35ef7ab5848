// Real polynomials as Eigen vectors of coefficients in DESCENDING powers, as MATLAB and scipy
// store them: p = [p0, p1, ..., pn] means p0 x^n + p1 x^(n-1) + ... + pn.
// Promises: results never carry leading zeros unless stated; roots come from the eigenvalues
// of the companion matrix (Eigen), never from a hand-written solver.
#pragma once

#include <complex>
#include <optional>
#include <vector>

#include <Eigen/Dense>

namespace cosim {

using Roots = std::vector<std::complex<double>>;

// Drops leading coefficients that are exactly zero; an all-zero polynomial becomes [0].
Eigen::VectorXd poly_trim(const Eigen::VectorXd& p);

// Drops leading coefficients whose magnitude is at most relative_tol times the scale of that
// same power: |p[i]| <= relative_tol * scale[i]. Used where p is a difference of two
// computed polynomials (scale = their coefficient magnitudes) and exact zeros come out as
// rounding noise. p and scale have the same length.
Eigen::VectorXd poly_trim_relative(const Eigen::VectorXd& p, const Eigen::VectorXd& scale,
                                   double relative_tol);

// Degree of the trimmed polynomial (0 for constants, including the zero polynomial).
Eigen::Index poly_degree(const Eigen::VectorXd& p);

Eigen::VectorXd poly_multiply(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
Eigen::VectorXd poly_add(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

// p(x) by Horner's rule.
std::complex<double> poly_evaluate(const Eigen::VectorXd& p, std::complex<double> x);

// All roots of p (empty for a constant). Throws InputError for the zero polynomial.
Roots poly_roots(const Eigen::VectorXd& p);

// The monic polynomial prod (x - r_i) with real coefficients. The roots must form a
// conjugate-closed set (every complex root paired with its conjugate, to relative 1e-9);
// throws InputError otherwise, since no real polynomial has those roots.
Eigen::VectorXd poly_from_roots(const Roots& roots);

// The roots split into real ones and conjugate pairs (each pair listed by its member with
// positive imaginary part); `unpaired` holds the first root without a partner, if any.
struct RootPairing {
  std::vector<double> real_roots;
  std::vector<std::complex<double>> upper_pair_members;
  std::optional<std::complex<double>> unpaired;
};
RootPairing pair_conjugates(const Roots& roots);

// True when every non-real root has a conjugate partner (same multiplicity), relative 1e-9.
bool is_conjugate_closed(const Roots& roots);

}  // namespace cosim
