// The continuous-to-discrete methods cosim offers, with their scenario-file names.
#pragma once

#include <string_view>

namespace cosim {

enum class DiscretizationMethod {
  zoh,             // zero-order hold: exact for piecewise-constant inputs
  foh,             // first-order (triangle) hold: exact for piecewise-linear inputs
  impulse,         // impulse invariant, h_d[k] = T h(kT) (scipy/MATLAB scaling)
  tustin,          // bilinear s = 2/T (z-1)/(z+1)
  tustin_prewarp,  // bilinear s = w0/tan(w0 T/2) (z-1)/(z+1), exact at w0
  forward_euler,   // s = (z-1)/T
  backward_euler,  // s = (z-1)/(T z)
  matched,         // matched pole-zero, z = exp(s T) (Octave's gain convention)
};

// Names: "zoh", "foh", "impulse", "tustin", "prewarp", "forward_euler", "backward_euler",
// "matched". Throws InputError listing them for anything else.
DiscretizationMethod parse_discretization_method(std::string_view name);

// The name parse_discretization_method accepts.
std::string_view to_string(DiscretizationMethod method);

}  // namespace cosim
