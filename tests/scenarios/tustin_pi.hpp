// A PI controller Kp + Ki / s by Tustin at period T, written out as its difference equation
// u_k = u_{k-1} + b0 e_k + b1 e_{k-1}: the scenario tests' independent route to what the
// `pid` controllers of a lifted loop command.
#pragma once

#include <complex>

namespace cosim::test {

struct TustinPi {
  double b0, b1;
  double u = 0.0, e = 0.0;
  TustinPi(double Kp, double Ki, double T) : b0(Kp + Ki * T / 2.0), b1(-Kp + Ki * T / 2.0) {}
  double update(double error) {
    u += b0 * error + b1 * e;
    e = error;
    return u;
  }
  // Its transfer function C(z) = (b0 z + b1) / (z - 1) at z.
  std::complex<double> at(std::complex<double> z) const { return (b0 * z + b1) / (z - 1.0); }
};

}  // namespace cosim::test
