#include "cosim/controllers/state_feedback.hpp"

#include "cosim/core/error.hpp"

namespace cosim {

StateFeedback::StateFeedback(Eigen::RowVectorXd K, double kr) : K_(std::move(K)), kr_(kr) {
  if (K_.size() == 0) throw InputError("state feedback: K is empty");
  if (!K_.allFinite() || !std::isfinite(kr_))
    throw InputError("state feedback: K and kr must be finite");
}

double StateFeedback::update(double reference, std::span<const double> states) {
  const Eigen::Map<const Eigen::VectorXd> x(states.data(), K_.size());
  return -K_.dot(x) + kr_ * reference;
}

nlohmann::json StateFeedback::describe() const {
  return {{"type", "state_feedback"},
          {"K", std::vector<double>(K_.data(), K_.data() + K_.size())},
          {"kr", kr_}};
}

}  // namespace cosim
