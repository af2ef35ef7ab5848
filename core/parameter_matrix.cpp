#include "cosim/core/parameter_matrix.hpp"

#include <algorithm>
#include <cmath>

#include "cosim/core/eigen_conversions.hpp"

namespace cosim {

Eigen::MatrixXd parameter_matrix(ParameterMap& m, std::string_view key, PlainList plain) {
  const ParameterNode& n = m.node(key);
  if (n.is_scalar()) return Eigen::MatrixXd::Constant(1, 1, m.number(key));
  if (!n.is_list() || n.size() == 0) m.fail(key, "expected a number, a list or a list of rows");
  // A model's states, inputs and outputs are its rows and columns: each within the order.
  const std::size_t columns = n[0].is_list() ? n[0].size() : 1;
  m.require_within(key, Limit::model_order, static_cast<double>(std::max(n.size(), columns)),
                   "rows or columns of the matrix");
  if (!n[0].is_list()) {
    const Eigen::VectorXd v = to_eigen(m.numbers(key));
    return plain == PlainList::column ? Eigen::MatrixXd(v) : Eigen::MatrixXd(v.transpose());
  }
  Eigen::MatrixXd out(static_cast<Eigen::Index>(n.size()), static_cast<Eigen::Index>(n[0].size()));
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].is_list() || n[i].size() != n[0].size()) {
      m.fail(key, "rows must be lists of the same length");
    }
    for (std::size_t j = 0; j < n[i].size(); ++j) {
      const std::optional<double> v = n[i][j].number();
      if (!v || !std::isfinite(*v)) m.fail(key, "expected finite numbers");
      out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = *v;
    }
  }
  return out;
}

Eigen::VectorXd parameter_coefficients(ParameterMap& m, std::string_view key) {
  const std::vector<double> c = m.numbers(key);
  if (c.empty()) m.fail(key, "needs at least one coefficient");
  m.require_within(key, Limit::model_order, static_cast<double>(c.size() - 1),
                   "degree of the polynomial");
  return to_eigen(c);
}

}  // namespace cosim
