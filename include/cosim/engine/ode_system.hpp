// What the integrator integrates: dx/dt = f(t, x). rhs() runs inside CVODE, so an
// implementation allocates nothing; an exception it throws is caught at the C boundary.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <span>

namespace cosim {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual std::size_t size() const = 0;
  virtual void rhs(double t_s, std::span<const double> x, std::span<double> dxdt) = 0;
  // Functions g(t, x) whose zero crossings the integrator locates and stops at (events
  // inside the plant); none by default. Runs inside CVODE like rhs().
  virtual std::size_t crossing_count() const { return 0; }
  virtual void crossings(double t_s, std::span<const double> x, std::span<double> g) {
    (void)t_s, (void)x, (void)g;
  }
  // df/dx (size() x size()) when it is one constant matrix, f = A x + g(t) (a linear plant):
  // CVODE then takes it instead of forming difference quotients. nullptr otherwise. The
  // matrix must outlive the integrator.
  virtual const Eigen::MatrixXd* constant_jacobian() const { return nullptr; }
};

// What wants the state at times inside an advance (log points) without stopping the
// integrator there: it is handed the interpolated state at each time it asks for.
class DenseOutput {
 public:
  virtual ~DenseOutput() = default;
  // The next time [s] it wants a state at; +infinity for none.
  virtual double next_output_s() const = 0;
  // x at t_s = next_output_s(); then it moves on to its next time.
  virtual void output(double t_s, std::span<const double> x) = 0;
};

}  // namespace cosim
