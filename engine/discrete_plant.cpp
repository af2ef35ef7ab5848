#include "cosim/engine/discrete_plant.hpp"

#include <algorithm>

namespace cosim {

namespace {

// Shifts a history one sample back and puts the newest value in front.
void push_front(std::vector<double>& history, double newest) {
  if (history.empty()) return;
  std::copy_backward(history.begin(), history.end() - 1, history.end());
  history.front() = newest;
}

}  // namespace

DifferenceEquationPlant::DifferenceEquationPlant(Eigen::VectorXd y, Eigen::VectorXd u,
                                                 std::vector<double> past_y,
                                                 std::vector<double> past_u,
                                                 std::vector<double> first_outputs)
    : a_(std::move(y)),
      b_(std::move(u)),
      past_y_(std::move(past_y)),
      past_u_(std::move(past_u)),
      first_outputs_(std::move(first_outputs)) {
  past_y_.resize(static_cast<std::size_t>(a_.size() - 1), 0.0);
  past_u_.resize(static_cast<std::size_t>(b_.size() - 1), 0.0);
}

double DifferenceEquationPlant::output(double u) const {
  if (k_ < first_outputs_.size()) return first_outputs_[k_];
  double sum = b_[0] * u;
  for (std::size_t i = 0; i < past_u_.size(); ++i) {
    sum += b_[static_cast<Eigen::Index>(i + 1)] * past_u_[i];
  }
  for (std::size_t i = 0; i < past_y_.size(); ++i) {
    sum -= a_[static_cast<Eigen::Index>(i + 1)] * past_y_[i];
  }
  return sum / a_[0];
}

void DifferenceEquationPlant::advance(double u, double y) {
  push_front(past_y_, y);
  push_front(past_u_, u);
  ++k_;
}

StateSpacePlant::StateSpacePlant(Eigen::MatrixXd A, Eigen::VectorXd B, Eigen::RowVectorXd C,
                                 double D, Eigen::VectorXd x0)
    : A_(std::move(A)),
      B_(std::move(B)),
      C_(std::move(C)),
      D_(D),
      x_(std::move(x0)),
      next_(x_.size()) {}

void StateSpacePlant::advance(double u, double /*y*/) {
  next_.noalias() = A_ * x_;
  next_ += B_ * u;
  x_.swap(next_);
}

std::vector<std::string> StateSpacePlant::state_names() const {
  std::vector<std::string> names;
  for (Eigen::Index i = 0; i < x_.size(); ++i) names.push_back("x" + std::to_string(i + 1));
  return names;
}

}  // namespace cosim
