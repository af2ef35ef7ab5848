// Responses of discrete systems in closed form, as sums of modes:
//   y(k) = sum c * k^j * p^k  +  sum d * delta(k - q),      k = 0, 1, 2, ...
// obtained from the partial fractions of Y(z)/z (the z-transform of y divided by z): a
// term r/(z - p)^j of Y(z)/z is r z/(z - p)^j in Y(z), whose inverse is
// r C(k, j-1) p^(k-j+1), a polynomial of degree j-1 in k times p^k; poles at z = 0 give the
// finitely many impulses delta(k - q) (r/z^j is r delta(k - j + 1)).
// Each mode records whether its pole belongs to the system, to the input, or to both
// (resonance). The split into a transient part (system modes and impulses) and a
// steady-state part (input modes) exists only when every system pole is strictly inside
// the unit circle and no system pole is an input pole; otherwise `no_split_reason` says why.
// Complex poles appear in conjugate pairs with conjugate coefficients, so y is real.
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "cosim/lti/residue.hpp"

namespace cosim {

enum class ModeOrigin { system, input, system_and_input };

struct Mode {
  std::complex<double> coefficient;
  std::complex<double> pole;
  int k_power = 0;  // the term is coefficient * k^k_power * pole^k
  ModeOrigin origin = ModeOrigin::system;
};

struct DelayedImpulse {
  double coefficient = 0.0;
  int delay = 0;  // coefficient * delta(k - delay)
};

struct ModalResponse {
  std::vector<Mode> modes;
  std::vector<DelayedImpulse> impulses;
  std::optional<std::string> no_split_reason;  // empty when the transient/steady split exists
};

// Builds the response (modes in the pole order of comes_before, then by power of k;
// impulses by delay) and decides whether the transient/steady-state split exists.
ModalResponse make_modal_response(std::vector<Mode> modes, std::vector<DelayedImpulse> impulses);

// The inverse z-transform of Y(z) = z * (y_over_z), y_over_z strictly proper; a pole's
// origin comes from matching it (is_same_pole) against the system's and the input's poles.
ModalResponse inverse_z_transform(const PartialFractions& y_over_z, const Roots& system_poles,
                                  const Roots& input_poles);

double value_at(const ModalResponse& response, int k);
std::vector<double> samples(const ModalResponse& response, int count);  // y(0..count-1)

// Throw InputError with no_split_reason when the split does not exist.
ModalResponse transient_part(const ModalResponse& response);     // system modes, impulses
ModalResponse steady_state_part(const ModalResponse& response);  // input modes

// One line, "y(k) = 8.0415 * 0.8660^k - 0.0415 * (-0.8660)^k - 8 + 1 * k" (format in
// docs/lti.md): system modes, impulses, shared modes, input modes; each group of a pole in
// increasing power of k. Coefficients round to 4 decimals with trailing zeros dropped and
// terms that round to 0 left out; bases print with 4 decimals; a conjugate pair prints as
// r^k * (A * cos(theta k) + B * sin(theta k)).
std::string format_response(const ModalResponse& response, const std::string& output_name = "y");

}  // namespace cosim
