// What the integrator integrates: dx/dt = f(t, x). rhs() runs inside CVODE, so an
// implementation allocates nothing; an exception it throws is caught at the C boundary.
#pragma once

#include <cstddef>
#include <span>

namespace cosim {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual std::size_t size() const = 0;
  virtual void rhs(double t_s, std::span<const double> x, std::span<double> dxdt) = 0;
};

}  // namespace cosim
