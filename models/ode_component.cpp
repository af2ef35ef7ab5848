#include "cosim/models/ode_component.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "cosim/core/text.hpp"
#include "cosim/engine/difference_linearization.hpp"
#include "models/ode_expression.hpp"

namespace cosim {

namespace {

// The reserved name of the time variable.
constexpr std::string_view kTime = "t";

// Everything an ode component is, read and parsed from its scenario mapping.
struct OdeModel {
  std::vector<std::string> states, inputs, outputs;
  std::vector<double> initial_state;
  std::vector<double> operating_state, operating_input;
  // What the expressions read: the states, the inputs, then t. Owned on the heap so that
  // the parsers' pointers into it survive moving the model.
  std::unique_ptr<double[]> variables;
  std::vector<OdeExpression> derivatives, output_expressions;
  nlohmann::json given;
};

class OdeComponent final : public Component {
 public:
  OdeComponent(std::string name, OdeModel model)
      : Component(std::move(name)), m_(std::move(model)) {
    feedthrough_ = std::any_of(
        m_.output_expressions.begin(), m_.output_expressions.end(), [&](const OdeExpression& e) {
          return std::any_of(m_.inputs.begin(), m_.inputs.end(),
                             [&](const std::string& input) { return e.reads(input); });
        });
  }

  std::vector<std::string> state_names() const override { return m_.states; }
  std::vector<std::string> input_names() const override { return m_.inputs; }
  std::vector<std::string> output_names() const override { return m_.outputs; }
  std::vector<double> initial_state() const override { return m_.initial_state; }
  bool has_direct_feedthrough() const override { return feedthrough_; }

  void outputs(double t_s, std::span<const double> x, std::span<const double> u,
               std::span<double> y) const override {
    bind(t_s, x, u);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = m_.output_expressions[i].value();
  }
  void derivatives(double t_s, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override {
    bind(t_s, x, u);
    for (std::size_t i = 0; i < dxdt.size(); ++i) dxdt[i] = m_.derivatives[i].value();
  }

  LinearBlock linearization() const override {
    return central_difference_linearization(*this, 0.0, m_.operating_state, m_.operating_input);
  }
  std::string linearization_note() const override {
    std::vector<std::string> at;
    for (std::size_t i = 0; i < m_.states.size(); ++i) {
      at.push_back(m_.states[i] + " = " + number_text(m_.operating_state[i]));
    }
    for (std::size_t i = 0; i < m_.inputs.size(); ++i) {
      at.push_back(m_.inputs[i] + " = " + number_text(m_.operating_input[i]));
    }
    return "component '" + name() + "': an ode, linearized by central differences at " +
           (at.empty() ? std::string("t = 0") : joined(at));
  }
  // Its linear model holds at the operating point only, which models no region.
  bool acts_linearly(std::span<const double>, std::span<const double>) const override {
    return false;
  }
  nlohmann::json parameters() const override { return m_.given; }

 private:
  // Where the parsers read x, u and t.
  void bind(double t_s, std::span<const double> x, std::span<const double> u) const {
    double* v = m_.variables.get();
    std::copy(x.begin(), x.end(), v);
    std::copy(u.begin(), u.end(), v + x.size());
    v[x.size() + u.size()] = t_s;
  }

  OdeModel m_;
  bool feedthrough_ = false;
};

// A name an expression can read: letters, digits and _, not starting with a digit (as
// muparser takes them), not t, and not a name of another kind.
void check_name(ParameterMap& p, std::string_view key, const std::string& name,
                std::set<std::string, std::less<>>& taken) {
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) ||
      !std::all_of(name.begin(), name.end(), word)) {
    p.fail(key, "'" + name + "' is not a name (letters, digits and _, not starting with a digit)");
  }
  if (name == kTime) p.fail(key, "'t' is the time; name it otherwise");
  if (!taken.insert(name).second) p.fail(key, "'" + name + "' is named twice");
}

// The values of a mapping of names, in file order, each name checked.
std::vector<std::pair<std::string, double>> named_values(
    ParameterMap& p, std::string_view key, std::set<std::string, std::less<>>& taken) {
  ParameterMap values = p.map(key);
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& name : values.keys()) {
    check_name(p, key, name, taken);
    out.emplace_back(name, values.number(name));
  }
  return out;
}

// One expression per state, under `derivatives`, in the states' order.
std::vector<OdeExpression> derivative_expressions(ParameterMap& p, const OdeModel& m,
                                                  const ExpressionNames& names) {
  ParameterMap given = p.map("derivatives");
  for (const std::string& key : given.keys()) {
    if (std::find(m.states.begin(), m.states.end(), key) == m.states.end()) {
      given.fail(key, "not a state (states: " + joined(m.states) + ")");
    }
  }
  std::vector<OdeExpression> out;
  for (const std::string& state : m.states) {
    if (!given.has(state)) p.fail("derivatives", "no derivative of state '" + state + "'");
    out.emplace_back(given, state, names);
  }
  return out;
}

}  // namespace

std::unique_ptr<Component> make_ode_component(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  OdeModel m;
  std::set<std::string, std::less<>> taken;
  const auto states = named_values(p, "states", taken);
  if (states.empty()) p.fail("states", "needs at least one state");
  for (const auto& [name, value] : states) {
    m.states.push_back(name);
    m.initial_state.push_back(value);
  }
  if (p.has("inputs")) {
    m.inputs = p.strings("inputs");
    for (const std::string& name : m.inputs) check_name(p, "inputs", name, taken);
  }
  p.allow("inputs");
  ExpressionNames names;
  if (p.has("parameters")) names.constants = named_values(p, "parameters", taken);
  p.allow("parameters");

  const std::size_t n = m.states.size(), k = m.inputs.size();
  names.variables = m.states;
  names.variables.insert(names.variables.end(), m.inputs.begin(), m.inputs.end());
  names.variables.emplace_back(kTime);
  m.variables = std::make_unique<double[]>(n + k + 1);
  std::copy(m.initial_state.begin(), m.initial_state.end(), m.variables.get());
  names.values = m.variables.get();

  m.derivatives = derivative_expressions(p, m, names);
  ParameterMap outputs = p.map("outputs");
  std::set<std::string, std::less<>> output_names;  // apart from the others: y: y is fine
  for (const std::string& name : outputs.keys()) {
    check_name(p, "outputs", name, output_names);
    m.outputs.push_back(name);
    m.output_expressions.emplace_back(outputs, name, names);
  }
  if (m.outputs.empty()) p.fail("outputs", "needs at least one output");

  m.operating_state.assign(n, 0.0);
  m.operating_input.assign(k, 0.0);
  nlohmann::json operating = nlohmann::json::object();
  if (p.has("operating_point")) {
    ParameterMap at = p.map("operating_point");
    for (const std::string& name : at.keys()) {
      const auto state = std::find(m.states.begin(), m.states.end(), name);
      const auto input = std::find(m.inputs.begin(), m.inputs.end(), name);
      if (state == m.states.end() && input == m.inputs.end()) {
        at.fail(name, "not a state or an input (states: " + joined(m.states) +
                          "; inputs: " + joined(m.inputs) + ")");
      }
      const double value = at.number(name);
      (state != m.states.end()
           ? m.operating_state[static_cast<std::size_t>(state - m.states.begin())]
           : m.operating_input[static_cast<std::size_t>(input - m.inputs.begin())]) = value;
      operating[name] = value;
    }
  }
  p.allow("operating_point");

  nlohmann::json& given = m.given;
  for (const auto& [name, value] : states) given["states"][name] = value;
  given["inputs"] = m.inputs;
  given["parameters"] = nlohmann::json::object();
  for (const auto& [name, value] : names.constants) given["parameters"][name] = value;
  for (std::size_t i = 0; i < n; ++i) given["derivatives"][m.states[i]] = m.derivatives[i].text();
  for (std::size_t i = 0; i < m.outputs.size(); ++i) {
    given["outputs"][m.outputs[i]] = m.output_expressions[i].text();
  }
  if (!operating.empty()) given["operating_point"] = operating;
  return std::make_unique<OdeComponent>(context.name, std::move(m));
}

}  // namespace cosim
