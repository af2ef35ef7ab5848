#include "cosim/lti/modal_response.hpp"

#include <algorithm>
#include <cmath>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

using Complex = std::complex<double>;

// A pole this close to the unit circle (relative) is on it: rounding of a pole at z = 1 or
// e^(i w) must not decide whether a mode dies out.
constexpr double kUnitCircleTolerance = 1e-9;

std::string pole_text(Complex p) {
  if (p.imag() == 0.0) return std::to_string(p.real());
  return std::to_string(p.real()) + (p.imag() < 0 ? " - " : " + ") +
         std::to_string(std::abs(p.imag())) + "i";
}

std::optional<std::string> why_no_split(const std::vector<Mode>& modes) {
  for (const Mode& mode : modes) {
    if (mode.origin == ModeOrigin::system_and_input) {
      return "no transient/steady-state split: the system pole " + pole_text(mode.pole) +
             " is also a pole of the input (resonance), so their modes merge into k^j p^k terms "
             "that belong to neither part";
    }
  }
  for (const Mode& mode : modes) {
    if (mode.origin == ModeOrigin::system && std::abs(mode.pole) >= 1.0 - kUnitCircleTolerance) {
      return "no transient/steady-state split: the system pole " + pole_text(mode.pole) +
             (std::abs(mode.pole) > 1.0 + kUnitCircleTolerance ? " lies outside" : " lies on") +
             " the unit circle, so its mode never dies out";
    }
  }
  return std::nullopt;
}

ModeOrigin origin_of(Complex pole, const Roots& system_poles, const Roots& input_poles) {
  const auto matches = [&](const Roots& roots) {
    return std::any_of(roots.begin(), roots.end(),
                       [&](Complex r) { return is_same_pole(r, pole); });
  };
  const bool system = matches(system_poles);
  const bool input = matches(input_poles);
  if (system && input) return ModeOrigin::system_and_input;
  return input ? ModeOrigin::input : ModeOrigin::system;
}

// Ascending coefficients in k of C(k, j-1) = k (k-1) ... (k-j+2) / (j-1)!.
std::vector<double> binomial_in_k(int j) {
  std::vector<double> c{1.0};
  for (int i = 0; i + 1 < j; ++i) {
    std::vector<double> next(c.size() + 1, 0.0);
    for (std::size_t q = 0; q < c.size(); ++q) {
      next[q + 1] += c[q] / static_cast<double>(i + 1);
      next[q] -= c[q] * static_cast<double>(i) / static_cast<double>(i + 1);
    }
    c = next;
  }
  return c;
}

ModalResponse select(const ModalResponse& response, ModeOrigin origin, bool with_impulses) {
  if (response.no_split_reason) throw InputError(*response.no_split_reason);
  ModalResponse part;
  for (const Mode& mode : response.modes) {
    if (mode.origin == origin) part.modes.push_back(mode);
  }
  if (with_impulses) part.impulses = response.impulses;
  return part;
}

}  // namespace

ModalResponse make_modal_response(std::vector<Mode> modes, std::vector<DelayedImpulse> impulses) {
  std::stable_sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) {
    if (comes_before(a.pole, b.pole)) return true;
    return !comes_before(b.pole, a.pole) && a.k_power < b.k_power;
  });
  std::stable_sort(
      impulses.begin(), impulses.end(),
      [](const DelayedImpulse& a, const DelayedImpulse& b) { return a.delay < b.delay; });
  std::optional<std::string> reason = why_no_split(modes);
  return ModalResponse{std::move(modes), std::move(impulses), std::move(reason)};
}

ModalResponse inverse_z_transform(const PartialFractions& y_over_z, const Roots& system_poles,
                                  const Roots& input_poles) {
  if (y_over_z.direct.size() > 0) {
    throw InputError(
        "inverse z-transform: Y(z)/z is not strictly proper, so y would start before k = 0 "
        "(an improper system)");
  }
  std::vector<Mode> modes;
  std::vector<DelayedImpulse> impulses;
  for (const PoleTerm& term : y_over_z.terms) {
    const Complex p = term.pole;
    if (p == 0.0) {
      // r_j / z^j in Y(z)/z is r_j z^(1-j) in Y(z): an impulse j - 1 samples late.
      for (int j = 1; j <= term.multiplicity(); ++j) {
        impulses.push_back({term.residues[static_cast<std::size_t>(j - 1)].real(), j - 1});
      }
      continue;
    }
    // r_j z/(z-p)^j  <->  r_j p^(1-j) C(k, j-1) p^k, collected by power of k.
    std::vector<Complex> by_power(static_cast<std::size_t>(term.multiplicity()), 0.0);
    for (int j = 1; j <= term.multiplicity(); ++j) {
      const Complex scale =
          term.residues[static_cast<std::size_t>(j - 1)] * std::pow(p, static_cast<double>(1 - j));
      const std::vector<double> polynomial = binomial_in_k(j);
      for (std::size_t q = 0; q < polynomial.size(); ++q) by_power[q] += scale * polynomial[q];
    }
    const ModeOrigin origin = origin_of(p, system_poles, input_poles);
    for (std::size_t q = 0; q < by_power.size(); ++q) {
      const Complex c = p.imag() == 0.0 ? Complex(by_power[q].real()) : by_power[q];
      modes.push_back(Mode{c, p, static_cast<int>(q), origin});
    }
  }
  return make_modal_response(std::move(modes), std::move(impulses));
}

double value_at(const ModalResponse& response, int k) {
  double y = 0.0;
  for (const Mode& mode : response.modes) {
    const double k_factor = std::pow(static_cast<double>(k), mode.k_power);
    // Real powers of real poles are exact for 0.5^k, (-1)^k, 2^k.
    const Complex pole_factor = mode.pole.imag() == 0.0
                                    ? Complex(std::pow(mode.pole.real(), k))
                                    : std::pow(mode.pole, static_cast<double>(k));
    y += (mode.coefficient * k_factor * pole_factor).real();
  }
  for (const DelayedImpulse& impulse : response.impulses) {
    if (impulse.delay == k) y += impulse.coefficient;
  }
  return y;
}

std::vector<double> samples(const ModalResponse& response, int count) {
  std::vector<double> y;
  for (int k = 0; k < count; ++k) y.push_back(value_at(response, k));
  return y;
}

ModalResponse transient_part(const ModalResponse& response) {
  return select(response, ModeOrigin::system, true);
}

ModalResponse steady_state_part(const ModalResponse& response) {
  return select(response, ModeOrigin::input, false);
}

}  // namespace cosim
