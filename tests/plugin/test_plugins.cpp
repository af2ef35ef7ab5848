// The plugins the plugin tests load, written as a plugin author would: C++ classes turned
// into entry points by cosim/plugin_adapter.hpp, built as one MODULE library that links
// nothing of cosim. Each has the twin of a built-in type, or fails on purpose.
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/plugin_adapter.hpp"

namespace {

// The parameters as plugin.h passes them, refusing keys the plugin does not know.
nlohmann::json read_parameters(const std::string& text, const std::vector<std::string>& known) {
  const nlohmann::json parameters = nlohmann::json::parse(text);
  for (const auto& item : parameters.items()) {
    bool is_known = false;
    for (const std::string& key : known) is_known |= item.key() == key;
    if (!is_known) throw std::invalid_argument("unknown parameter '" + item.key() + "'");
  }
  return parameters;
}

// A PI on e = r - y with a backward-Euler integral: C(z) = (b0 z + b1) / (z - 1) with
// b0 = Kp + Ki T, b1 = -Kp, run in direct form II transposed with the operations of the
// built-in `transfer_function` type, so both give the same doubles.
class PiController {
 public:
  PiController(const std::string& parameters_json, double period_s) {
    const nlohmann::json p = read_parameters(parameters_json, {"Kp", "Ki"});
    const double Kp = p.at("Kp").get<double>(), Ki = p.at("Ki").get<double>();
    b0_ = Kp + Ki * period_s;
    b1_ = -Kp;
  }
  std::uint32_t measurement_count() const { return 1; }
  double update(double reference, const double* measurements, std::uint32_t) {
    const double e = reference - measurements[0];
    const double u = b0_ * e + delay_;
    delay_ = b1_ * e - a1_ * u;
    return u;
  }

 private:
  double b0_ = 0.0, b1_ = 0.0;
  double a1_ = -1.0;  // den = z - 1
  double delay_ = 0.0;
};

class ThrowsInCreate {
 public:
  ThrowsInCreate(const std::string&, double) {
    throw std::runtime_error("the gain table 'gains.csv' is missing");
  }
  std::uint32_t measurement_count() const { return 1; }
  double update(double, const double*, std::uint32_t) { return 0.0; }
};

// Runs as a proportional gain of 1 until tick `fail_at_tick`, where it throws.
class ThrowsInUpdate {
 public:
  ThrowsInUpdate(const std::string& parameters_json, double) {
    fail_at_tick_ = read_parameters(parameters_json, {"fail_at_tick"}).at("fail_at_tick");
  }
  std::uint32_t measurement_count() const { return 1; }
  double update(double reference, const double* measurements, std::uint32_t) {
    if (tick_++ == fail_at_tick_) throw std::runtime_error("the integrator wound up past 1e6");
    return reference - measurements[0];
  }

 private:
  int tick_ = 0, fail_at_tick_ = 0;
};

// tau du/dt + u = v: the built-in `converter` without limits, the same operations.
class Lag {
 public:
  explicit Lag(const std::string& parameters_json)
      : tau_s_(read_parameters(parameters_json, {"tau"}).at("tau")) {
    if (!(tau_s_ > 0.0)) throw std::invalid_argument("tau must be > 0");
  }
  std::vector<std::string> state_names() const { return {"u"}; }
  std::vector<std::string> input_names() const { return {"v"}; }
  std::vector<std::string> output_names() const { return {"u"}; }
  bool direct_feedthrough() const { return false; }
  void outputs(double, const double* x, const double*, double* y) const { y[0] = x[0]; }
  void derivatives(double, const double* x, const double* u, double* dxdt) const {
    dxdt[0] = (u[0] - x[0]) / tau_s_;
  }
  void linearization(double* A, double* B, double* C, double*) const {
    A[0] = -1.0 / tau_s_;
    B[0] = 1.0 / tau_s_;
    C[0] = 1.0;
  }

 private:
  double tau_s_;
};

// The lag without a linear model: the host differentiates it numerically.
class LagWithoutModel {
 public:
  explicit LagWithoutModel(const std::string& parameters_json) : lag_(parameters_json) {}
  std::vector<std::string> state_names() const { return lag_.state_names(); }
  std::vector<std::string> input_names() const { return lag_.input_names(); }
  std::vector<std::string> output_names() const { return lag_.output_names(); }
  bool direct_feedthrough() const { return false; }
  void outputs(double t, const double* x, const double* u, double* y) const {
    lag_.outputs(t, x, u, y);
  }
  void derivatives(double t, const double* x, const double* u, double* dxdt) const {
    lag_.derivatives(t, x, u, dxdt);
  }

 private:
  Lag lag_;
};

// The lag until t = 0.5 s, after which its derivatives throw.
class FailingLag : public Lag {
 public:
  using Lag::Lag;
  void derivatives(double t_s, const double* x, const double* u, double* dxdt) const {
    if (t_s > 0.5) throw std::runtime_error("the lag's lookup table ends at 0.5 s");
    Lag::derivatives(t_s, x, u, dxdt);
  }
};

// State feedback with a command per row of K: u_i = -K_i x + kr_i r on the states the
// scenario lists, with the operations of the built-in `state_feedback` type with
// `commands` (scenarios/generic/two_zone_state_feedback.yaml's twin).
class StateFeedbackRows {
 public:
  StateFeedbackRows(const std::string& parameters_json, double /*period_s*/) {
    const nlohmann::json p = read_parameters(parameters_json, {"K", "kr"});
    K_ = p.at("K").get<std::vector<std::vector<double>>>();
    kr_ = p.at("kr").get<std::vector<double>>();
    if (K_.empty() || kr_.size() != K_.size())
      throw std::invalid_argument("K needs a row and kr an entry per command");
  }
  std::uint32_t measurement_count() const { return static_cast<std::uint32_t>(K_[0].size()); }
  std::uint32_t command_count() const { return static_cast<std::uint32_t>(K_.size()); }
  void update(double reference, const double* states, std::uint32_t count, double* commands) {
    for (std::size_t i = 0; i < K_.size(); ++i) {
      double Kx = 0.0;
      for (std::uint32_t j = 0; j < count; ++j) Kx += K_[i][j] * states[j];
      commands[i] = -Kx + kr_[i] * reference;
    }
  }

 private:
  std::vector<std::vector<double>> K_;
  std::vector<double> kr_;
};

}  // namespace

COSIM_PLUGIN_CONTROLLER(pi_controller, PiController);
COSIM_PLUGIN_CONTROLLER(state_feedback_rows, StateFeedbackRows);
COSIM_PLUGIN_CONTROLLER(throws_in_create, ThrowsInCreate);
COSIM_PLUGIN_CONTROLLER(throws_in_update, ThrowsInUpdate);
COSIM_PLUGIN_COMPONENT(lag, Lag);
COSIM_PLUGIN_COMPONENT(lag_without_model, LagWithoutModel);
COSIM_PLUGIN_COMPONENT(failing_lag, FailingLag);
