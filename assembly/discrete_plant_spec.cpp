#include "cosim/assembly/discrete_plant_spec.hpp"

#include "assembly/scenario_time.hpp"

#include "cosim/assembly/scenario.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/parameter_matrix.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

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
  p.first = parameter_coefficients(m, "y");
  p.second = parameter_coefficients(m, "u");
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
  p.A = parameter_matrix(m, "A", PlainList::row);
  p.B = parameter_matrix(m, "B", PlainList::column);
  p.C = parameter_matrix(m, "C", PlainList::row);
  p.D = m.has("D") ? parameter_matrix(m, "D", PlainList::row) : Eigen::MatrixXd::Zero(1, 1);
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
  if (m.has("period")) p.period_s = time_span(m, "period");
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
    p.first = parameter_coefficients(tf, "num");
    p.second = parameter_coefficients(tf, "den");
    p.location = located_key(tf, "num");
    tf.reject_unknown_keys();
  } else {
    parse_state_space(m.map("state_space"), p);
  }
  m.reject_unknown_keys();
  return p;
}

ControllerSpec parse_discrete_controller(ParameterMap m, const DiscretePlantSpec& plant) {
  ControllerSpec c{m.string("type"),
                   plant.sample_period_s(),
                   0.0,
                   0.0,
                   "u",
                   m,
                   {},
                   {},
                   {},
                   {},
                   HoldKind::zero_order,
                   {}};
  if (m.has("period") && time_span(m, "period") != plant.sample_period_s()) {
    m.fail("period", "a controller of a discrete plant runs at the plant's period (" +
                         time_text(plant.sample_period_s()) + " s)");
  }
  m.allow("period");
  c.parameters = m;  // keeps the marks: the discrete loop builder checks the rest
  return c;
}

}  // namespace cosim
