#include "cosim/models/linear_components.hpp"

#include <set>

#include "cosim/core/complex_text.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/parameter_matrix.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/cancel_common_roots.hpp"
#include "cosim/lti/minimal_realization.hpp"
#include "cosim/lti/parameter_roots.hpp"
#include "cosim/lti/state_space.hpp"
#include "cosim/models/lti_component.hpp"

namespace cosim {

namespace {

nlohmann::json rows_of(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) rows.push_back(to_vector(M.row(i).transpose()));
  return rows;
}

nlohmann::json texts_of(const Roots& roots) {
  nlohmann::json texts = nlohmann::json::array();
  for (const auto r : roots) texts.push_back(complex_text(r));
  return texts;
}

// The component of a transfer function checked for properness by its caller: the
// controllable canonical form (linear_components.hpp says why).
std::unique_ptr<Component> realized(const ComponentContext& context, const TransferFunction& tf,
                                    nlohmann::json given) {
  const StateSpace ss = to_state_space(tf);
  return std::make_unique<LtiComponent>(context.name, LinearBlock{ss.A, ss.B, ss.C, ss.D},
                                        LinearPortNames{}, std::move(given));
}

// The names under `key` (count of them, distinct), or none (the defaults) when absent.
std::vector<std::string> port_names(ParameterMap& p, std::string_view key, Eigen::Index count,
                                    const std::string& what) {
  p.allow(key);
  if (!p.has(key)) return {};
  const std::vector<std::string> names = p.strings(key);
  if (static_cast<Eigen::Index>(names.size()) != count) {
    p.fail(key, "needs " + std::to_string(count) + " names (one per " + what + "), got " +
                    std::to_string(names.size()));
  }
  std::set<std::string, std::less<>> seen;
  for (const std::string& name : names) {
    if (name.empty()) p.fail(key, "a name is empty");
    if (!seen.insert(name).second) p.fail(key, "'" + name + "' is named twice");
  }
  return names;
}

// A zero that is also a pole (to lti/cancel_common_roots.hpp's tolerance) is a mode the
// output does not see or the input does not move: the realization would carry a state the
// model does not show, uncontrollable or unobservable, so it is refused, not simulated.
void require_minimal(ParameterMap& p, std::string_view key, const Roots& zeros,
                     const Roots& poles) {
  const Roots shared = common_roots(zeros, poles);
  if (shared.empty()) return;
  std::vector<std::string> texts;
  for (const auto r : shared) texts.push_back(complex_text(r));
  p.fail(key, "not minimal: " + joined(texts) + (shared.size() == 1 ? " is" : " are") +
                  " both a zero and a pole; cancel the common factor (the mode it hides "
                  "would not show in the output)");
}

// The same for a state-space model, by the staircase of lti/minimal_realization.hpp (not
// by roots): with C = I every state is seen, so what remains is the controllable part;
// with B = I every state is moved, so what remains is the observable part.
void require_minimal(ParameterMap& p, const LinearBlock& m) {
  const Eigen::Index n = m.A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const auto states_of = [](const StateSpace& ss) { return minimal_realization(ss).states(); };
  const Eigen::Index controllable =
      states_of({m.A, m.B, I, Eigen::MatrixXd::Zero(n, m.B.cols()), 0.0});
  const Eigen::Index observable =
      states_of({m.A, I, m.C, Eigen::MatrixXd::Zero(m.C.rows(), n), 0.0});
  if (controllable == n && observable == n) return;
  std::vector<std::string> what;
  if (controllable < n) {
    what.push_back(std::to_string(n - controllable) + " of " + std::to_string(n) +
                   " states uncontrollable (the inputs do not move them)");
  }
  if (observable < n) {
    what.push_back(std::to_string(n - observable) + " of " + std::to_string(n) +
                   " states unobservable (the outputs do not see them)");
  }
  p.fail("A", "not minimal: " + joined(what, "; ") +
                  "; remove the modes (a minimal realization has the same transfer matrix)");
}

std::string shape_text(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + " x " + std::to_string(M.cols());
}

}  // namespace

constexpr const char* kPlantProper = "a plant must be proper";

std::unique_ptr<Component> make_transfer_function_component(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  const TransferFunction tf = parameter_transfer_function(p, 0.0, kPlantProper);
  require_minimal(p, "num", cosim::zeros(tf), cosim::poles(tf));
  // The report gives the coefficients as written (tf is normalized to a monic den).
  return realized(context, tf,
                  {{"num", to_vector(parameter_coefficients(p, "num"))},
                   {"den", to_vector(parameter_coefficients(p, "den"))}});
}

std::unique_ptr<Component> make_zpk_component(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  const ZeroPoleGain zpk = parameter_zero_pole_gain(p, kPlantProper);
  require_minimal(p, "zeros", zpk.zeros, zpk.poles);
  return realized(
      context, to_transfer_function(zpk),
      {{"zeros", texts_of(zpk.zeros)}, {"poles", texts_of(zpk.poles)}, {"gain", zpk.gain}});
}

std::unique_ptr<Component> make_state_space_component(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  const Eigen::MatrixXd A = parameter_matrix(p, "A", PlainList::row);
  const Eigen::Index n = A.rows();
  if (A.cols() != n) p.fail("A", "must be square (states x states), got " + shape_text(A));
  const Eigen::MatrixXd B = parameter_matrix(p, "B", PlainList::column);
  if (B.rows() != n) {
    p.fail("B", "needs " + std::to_string(n) + " rows (one per state), got " + shape_text(B));
  }
  const Eigen::MatrixXd C = parameter_matrix(p, "C", PlainList::row);
  if (C.cols() != n) {
    p.fail("C", "needs " + std::to_string(n) + " columns (one per state), got " + shape_text(C));
  }
  const Eigen::MatrixXd D = p.has("D") ? parameter_matrix(p, "D", PlainList::row)
                                       : Eigen::MatrixXd::Zero(C.rows(), B.cols());
  p.allow("D");
  if (D.rows() != C.rows() || D.cols() != B.cols()) {
    p.fail("D", "must be " + std::to_string(C.rows()) + " x " + std::to_string(B.cols()) +
                    " (outputs x inputs), got " + shape_text(D));
  }
  LinearPortNames names{port_names(p, "states", n, "state"),
                        port_names(p, "inputs", B.cols(), "input"),
                        port_names(p, "outputs", C.rows(), "output")};
  require_minimal(p, LinearBlock{A, B, C, D});
  nlohmann::json given = {
      {"A", rows_of(A)}, {"B", rows_of(B)}, {"C", rows_of(C)}, {"D", rows_of(D)}};
  for (const auto& [key, list] :
       {std::pair{"states", &names.states}, std::pair{"inputs", &names.inputs},
        std::pair{"outputs", &names.outputs}}) {
    if (!list->empty()) given[key] = *list;
  }
  return std::make_unique<LtiComponent>(context.name, LinearBlock{A, B, C, D}, std::move(names),
                                        std::move(given));
}

}  // namespace cosim
