// Plants in discrete time, advanced one sample at a time without any integrator:
//  - DifferenceEquationPlant: the delay-form recursion
//      a_0 y(k) + a_1 y(k-1) + ... + a_n y(k-n) = b_0 u(k) + ... + b_m u(k-m)
//    with the past outputs and inputs as its memory (and optionally the first outputs
//    fixed, the initial values of a forward-form equation);
//  - StateSpacePlant: x(k+1) = A x(k) + B u(k), y(k) = C x(k) + D u(k).
// Per sample they allocate nothing: every buffer is sized on construction.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace cosim {

class DiscretePlant {
 public:
  virtual ~DiscretePlant() = default;
  // y(k) for the input u(k) (u only matters with direct feedthrough).
  virtual double output(double u) const = 0;
  // Takes u(k) and y(k) = output(u(k)), which the caller has computed already (a
  // difference equation keeps it as its memory), and moves to sample k + 1.
  virtual void advance(double u, double y) = 0;
  virtual bool has_direct_feedthrough() const = 0;
  // The state shown in the trace (state space: x(k); difference equations: none).
  virtual std::span<const double> state() const = 0;
  virtual std::vector<std::string> state_names() const = 0;
};

class DifferenceEquationPlant final : public DiscretePlant {
 public:
  // y = [a_0, ..., a_n] with a_0 != 0, u = [b_0, ..., b_m]; past_y = y(-1), y(-2), ... and
  // past_u = u(-1), ... (missing ones 0); first_outputs = y(0), y(1), ... taken as given.
  DifferenceEquationPlant(Eigen::VectorXd y, Eigen::VectorXd u, std::vector<double> past_y,
                          std::vector<double> past_u, std::vector<double> first_outputs);

  double output(double u) const override;
  void advance(double u, double y) override;
  bool has_direct_feedthrough() const override { return b_[0] != 0.0; }
  std::span<const double> state() const override { return {}; }
  std::vector<std::string> state_names() const override { return {}; }

 private:
  Eigen::VectorXd a_, b_;
  std::vector<double> past_y_, past_u_;  // [0] is one sample back
  std::vector<double> first_outputs_;
  std::size_t k_ = 0;
};

class StateSpacePlant final : public DiscretePlant {
 public:
  StateSpacePlant(Eigen::MatrixXd A, Eigen::VectorXd B, Eigen::RowVectorXd C, double D,
                  Eigen::VectorXd x0);

  double output(double u) const override { return C_.dot(x_) + D_ * u; }
  void advance(double u, double y) override;
  bool has_direct_feedthrough() const override { return D_ != 0.0; }
  std::span<const double> state() const override {
    return {x_.data(), static_cast<std::size_t>(x_.size())};
  }
  std::vector<std::string> state_names() const override;

 private:
  Eigen::MatrixXd A_;
  Eigen::VectorXd B_;
  Eigen::RowVectorXd C_;
  double D_;
  Eigen::VectorXd x_, next_;
};

}  // namespace cosim
