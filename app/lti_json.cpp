#include "app/lti_json.hpp"

#include <vector>

#include "cosim/lti/minimal_realization.hpp"

namespace cosim {

using nlohmann::json;

json vector_json(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) rows.push_back(vector_json(m.row(i).transpose()));
  return rows;
}

json roots_json(const Roots& roots) {
  json re = json::array(), im = json::array();
  for (const auto& r : roots) {
    re.push_back(r.real());
    im.push_back(r.imag());
  }
  return {{"re", re}, {"im", im}};
}

json transfer_function_json(const TransferFunction& tf) {
  const ZeroPoleGain zpk = to_zero_pole_gain(tf);
  return {{"num", vector_json(tf.num)},     {"den", vector_json(tf.den)},
          {"period", tf.period_s},          {"zeros", roots_json(zpk.zeros)},
          {"poles", roots_json(zpk.poles)}, {"gain", zpk.gain}};
}

json state_space_json(const StateSpace& ss) {
  return {{"A", matrix_json(ss.A)},
          {"B", matrix_json(ss.B)},
          {"C", matrix_json(ss.C)},
          {"D", matrix_json(ss.D)},
          {"transfer_function", transfer_function_json(minimal_transfer_function(ss))}};
}

}  // namespace cosim
