#include "cosim/assembly/discrete_plant_spec.hpp"

#include <cmath>

#include "cosim/assembly/scenario.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"

namespace cosim {

namespace {

Eigen::VectorXd coefficients(ParameterMap& m, std::string_view key) {
  const std::vector<double> c = m.numbers(key);
  if (c.empty()) m.fail(key, "needs at least one coefficient");
  return to_eigen(c);
}

// A matrix as a list of rows; a plain list of numbers is one row (or one column for B).
Eigen::MatrixXd matrix(ParameterMap& m, std::string_view key, bool list_is_column) {
  const ParameterNode& n = m.node(key);
  if (n.is_scalar()) return Eigen::MatrixXd::Constant(1, 1, m.number(key));
  if (!n.is_list() || n.size() == 0) m.fail(key, "expected a number, a list or a list of rows");
  if (!n[0].is_list()) {
    const Eigen::VectorXd v = to_eigen(m.numbers(key));
    return list_is_column ? Eigen::MatrixXd(v) : Eigen::MatrixXd(v.transpose());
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

// "file:line: plant.discrete.<kind>.<key>", where the model's own errors are reported.
std::string located_key(ParameterMap& m, std::string_view key) {
  return m.location(m.node(key)) + ": " + m.key_path(key);
}

void parse_difference_equation(ParameterMap m, DiscretePlantSpec& p) {
  const std::string form = m.string("form");
  if (form != "forward" && form != "delay") {
    m.fail("form", "unknown form '" + form +
                       "' (known: forward: a_n y(k+n) + ... + a_0 y(k) = b_m u(k+m) + ... + "
                       "b_0 u(k); delay: a_0 y(k) + a_1 y(k-1) + ... = b_0 u(k) + b_1 u(k-1) + "
                       "...)");
  }
  const bool forward = form == "forward";
  for (const std::string_view key : {"initial_y", "past_y", "past_u"}) {
    if (m.has(key) && forward != (key == "initial_y")) {
      m.fail(key, std::string("goes with form ") + (forward ? "delay" : "forward"));
    }
  }
  p.first = coefficients(m, "y");
  p.second = coefficients(m, "u");
  p.location = located_key(m, "u");
  const auto delays = [](const Eigen::VectorXd& c) {
    return static_cast<std::size_t>(c.size() - 1);
  };
  if (forward) {
    p.kind = DiscretePlantSpec::Kind::forward_difference;
    if (m.has("initial_y")) {
      p.initial_y = m.numbers("initial_y");
      if (p.initial_y.size() != delays(p.first)) {
        m.fail("initial_y", "gives y(0), ..., y(n-1): " + std::to_string(delays(p.first)) +
                                " values for this equation, got " +
                                std::to_string(p.initial_y.size()));
      }
    }
  } else {
    p.kind = DiscretePlantSpec::Kind::delay_difference;
    if (m.has("past_y")) p.past_y = m.numbers("past_y");
    if (m.has("past_u")) p.past_u = m.numbers("past_u");
    if (p.past_y.size() > delays(p.first)) {
      m.fail("past_y", "gives y(-1), y(-2), ...: at most " + std::to_string(delays(p.first)) +
                           " values for this equation");
    }
    if (p.past_u.size() > delays(p.second)) {
      m.fail("past_u", "gives u(-1), u(-2), ...: at most " + std::to_string(delays(p.second)) +
                           " values for this equation");
    }
  }
  m.reject_unknown_keys();
}

void parse_state_space(ParameterMap m, DiscretePlantSpec& p) {
  p.kind = DiscretePlantSpec::Kind::state_space;
  p.A = matrix(m, "A", false);
  p.B = matrix(m, "B", true);
  p.C = matrix(m, "C", false);
  p.D = m.has("D") ? matrix(m, "D", false) : Eigen::MatrixXd::Zero(1, 1);
  m.allow("D");
  const Eigen::Index n = p.A.rows();
  if (p.A.cols() != n) m.fail("A", "must be square");
  if (p.B.rows() != n || p.B.cols() != 1) {
    m.fail("B", "must be one column of " + std::to_string(n) + " (one input)");
  }
  if (p.C.cols() != n || p.C.rows() != 1) {
    m.fail("C", "must be one row of " + std::to_string(n) + " (one output)");
  }
  if (p.D.size() != 1) m.fail("D", "must be one number (one input, one output)");
  p.x0 = Eigen::VectorXd::Zero(n);
  if (m.has("x0")) {
    p.x0 = to_eigen(m.numbers("x0"));
    if (p.x0.size() != n) m.fail("x0", "needs " + std::to_string(n) + " values (one per state)");
  }
  m.allow("x0");
  p.location = located_key(m, "A");
  m.reject_unknown_keys();
}

}  // namespace

DiscretePlantSpec parse_discrete_plant(ParameterMap plant) {
  ParameterMap m = plant.map("discrete");
  plant.reject_unknown_keys();  // components, inputs, ... belong to continuous plants
  DiscretePlantSpec p;
  if (m.has("period")) p.period_s = m.positive_number("period");
  m.allow("period");
  const char* kinds[] = {"difference_equation", "transfer_function", "state_space"};
  int given = 0;
  for (const char* k : kinds) given += m.has(k) ? 1 : 0;
  if (given != 1) {
    m.fail_here("give exactly one of difference_equation, transfer_function and state_space");
  }
  if (m.has("difference_equation")) {
    parse_difference_equation(m.map("difference_equation"), p);
  } else if (m.has("transfer_function")) {
    ParameterMap tf = m.map("transfer_function");
    p.first = coefficients(tf, "num");
    p.second = coefficients(tf, "den");
    p.location = located_key(tf, "num");
    tf.reject_unknown_keys();
  } else {
    parse_state_space(m.map("state_space"), p);
  }
  m.reject_unknown_keys();
  return p;
}

ControllerSpec parse_discrete_controller(ParameterMap m, const DiscretePlantSpec& plant) {
  ControllerSpec c{m.string("type"), plant.sample_period_s(), 0.0, 0.0, "u", m};
  if (m.has("period") && m.positive_number("period") != plant.sample_period_s()) {
    m.fail("period", "a controller of a discrete plant runs at the plant's period (" +
                         std::to_string(plant.sample_period_s()) + ")");
  }
  m.allow("period");
  c.parameters = m;  // keeps the marks: the discrete loop builder checks the rest
  return c;
}

}  // namespace cosim
