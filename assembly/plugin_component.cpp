#include "cosim/assembly/plugin_component.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <set>

#include "assembly/plugin_entry.hpp"
#include "assembly/plugin_parameters.hpp"
#include "cosim/core/error.hpp"

namespace cosim {

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::vector<std::string> copied(const char* const* names, std::uint32_t count) {
  return count == 0 ? std::vector<std::string>{} : std::vector<std::string>(names, names + count);
}

// Step of the central differences at x = 0, u = 0: about 1e-6, where the truncation error
// (h^2) and the rounding error (eps / h) are both about 1e-10 of the derivatives' size; a
// power of two, so that +-h and the division by 2h round nothing.
const double kDifferenceStep = std::ldexp(1.0, -20);

}  // namespace

PluginComponent::PluginComponent(std::string name, std::string where,
                                 const cosim_plugin_component& plugin, nlohmann::json parameters)
    : Component(std::move(name)),
      where_(std::move(where)),
      plugin_(plugin),
      state_names_(copied(plugin.state_names, plugin.state_count)),
      input_names_(copied(plugin.input_names, plugin.input_count)),
      output_names_(copied(plugin.output_names, plugin.output_count)),
      parameters_(std::move(parameters)) {}

PluginComponent::~PluginComponent() { plugin_.destroy(plugin_.instance); }

void PluginComponent::fail(std::span<double> values) const noexcept {
  std::fill(values.begin(), values.end(), std::numeric_limits<double>::quiet_NaN());
  if (failure_[0] != '\0') return;
  std::memcpy(failure_.data(), error_.data(), failure_.size() - 1);
  if (failure_[0] == '\0') std::strcpy(failure_.data(), "no message");
}

void PluginComponent::outputs(double t_s, std::span<const double> x, std::span<const double> u,
                              std::span<double> y) const {
  if (plugin_.outputs(plugin_.instance, t_s, x.data(), u.data(), y.data(), error_.data(),
                      static_cast<std::uint32_t>(error_.size())) != COSIM_PLUGIN_OK) {
    fail(y);
  }
}

void PluginComponent::derivatives(double t_s, std::span<const double> x, std::span<const double> u,
                                  std::span<double> dxdt) const {
  if (plugin_.derivatives(plugin_.instance, t_s, x.data(), u.data(), dxdt.data(), error_.data(),
                          static_cast<std::uint32_t>(error_.size())) != COSIM_PLUGIN_OK) {
    fail(dxdt);
  }
}

LinearBlock PluginComponent::linearization() const {
  if (plugin_.linearization == nullptr) return difference_quotients();
  const auto n = static_cast<Eigen::Index>(state_names_.size());
  const auto m = static_cast<Eigen::Index>(input_names_.size());
  const auto p = static_cast<Eigen::Index>(output_names_.size());
  RowMajor A = RowMajor::Zero(n, n), B = RowMajor::Zero(n, m);
  RowMajor C = RowMajor::Zero(p, n), D = RowMajor::Zero(p, m);
  ErrorBuffer error{};
  if (plugin_.linearization(plugin_.instance, A.data(), B.data(), C.data(), D.data(), error.data(),
                            static_cast<std::uint32_t>(error.size())) != COSIM_PLUGIN_OK) {
    throw InputError(where_ + ": linearization failed: " + plugin_message(error));
  }
  return {A, B, C, D};
}

// Column j of each matrix is (f(z + h e_j) - f(z - h e_j)) / 2h at z = 0, z = (x, u).
LinearBlock PluginComponent::difference_quotients() const {
  const std::size_t n = state_names_.size(), m = input_names_.size(), p = output_names_.size();
  std::vector<double> x(n, 0.0), u(m, 0.0), dxdt(n), y(p);
  ErrorBuffer error{};
  const auto size = static_cast<std::uint32_t>(error.size());
  // [dx/dt; y] at the perturbed point.
  const auto evaluate = [&] {
    Eigen::VectorXd f(static_cast<Eigen::Index>(n + p));
    const bool ok =
        (n == 0 || plugin_.derivatives(plugin_.instance, 0.0, x.data(), u.data(), dxdt.data(),
                                       error.data(), size) == COSIM_PLUGIN_OK) &&
        plugin_.outputs(plugin_.instance, 0.0, x.data(), u.data(), y.data(), error.data(), size) ==
            COSIM_PLUGIN_OK;
    if (!ok)
      throw InputError(where_ + ": linearization at x = 0, u = 0 failed: " + plugin_message(error));
    std::copy(dxdt.begin(), dxdt.end(), f.data());
    std::copy(y.begin(), y.end(), f.data() + n);
    return f;
  };
  const auto column = [&](double& z) {
    z = kDifferenceStep;
    const Eigen::VectorXd plus = evaluate();
    z = -kDifferenceStep;
    const Eigen::VectorXd minus = evaluate();
    z = 0.0;
    return Eigen::VectorXd((plus - minus) / (2.0 * kDifferenceStep));
  };
  Eigen::MatrixXd of_x(n + p, n), of_u(n + p, m);
  for (std::size_t j = 0; j < n; ++j) of_x.col(static_cast<Eigen::Index>(j)) = column(x[j]);
  for (std::size_t j = 0; j < m; ++j) of_u.col(static_cast<Eigen::Index>(j)) = column(u[j]);
  const auto rows = static_cast<Eigen::Index>(n);
  return {of_x.topRows(rows), of_u.topRows(rows), of_x.bottomRows(of_x.rows() - rows),
          of_u.bottomRows(of_u.rows() - rows)};
}

bool PluginComponent::acts_linearly(std::span<const double>, std::span<const double>) const {
  return plugin_.linearization != nullptr;
}

std::string PluginComponent::linearization_note() const {
  if (plugin_.linearization != nullptr) return {};
  return "component '" + name() +
         "': its plugin gives no linear model; differentiated numerically at x = 0, u = 0";
}

namespace {

// The names of one kind as the plugin gave them: an array of `count` non-empty, unique
// strings.
void check_names(ParameterMap& p, const PluginEntry& entry, const char* kind,
                 const char* const* names, std::uint32_t count) {
  if (count == 0) return;
  const auto fail = [&](const std::string& what) {
    p.fail("symbol",
           entry.label() + " gave " + std::to_string(count) + " " + kind + "s but " + what);
  };
  if (names == nullptr) fail("no " + std::string(kind) + " names");
  std::set<std::string_view> seen;
  for (std::uint32_t i = 0; i < count; ++i) {
    if (names[i] == nullptr || names[i][0] == '\0') fail("an empty " + std::string(kind) + " name");
    if (!seen.insert(names[i]).second) fail(std::string(kind) + " '" + names[i] + "' twice");
  }
}

// What a component needs of the struct the plugin filled. Throws InputError at the
// scenario entry.
void check_component(ParameterMap& p, const PluginEntry& entry,
                     const cosim_plugin_component& plugin) {
  check_names(p, entry, "state", plugin.state_names, plugin.state_count);
  check_names(p, entry, "input", plugin.input_names, plugin.input_count);
  check_names(p, entry, "output", plugin.output_names, plugin.output_count);
  if (plugin.outputs == nullptr) p.fail("symbol", entry.label() + " gave no outputs function");
  if (plugin.state_count > 0 && plugin.derivatives == nullptr) {
    p.fail("symbol", entry.label() + " has states but gave no derivatives function");
  }
}

}  // namespace

std::unique_ptr<Component> make_plugin_component(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  const PluginEntry entry = find_plugin_entry(p);
  const nlohmann::json parameters = plugin_parameters(p, {"type", "library", "symbol"});

  cosim_plugin_component plugin{};
  std::array<char, 1024> error{};
  const auto create = reinterpret_cast<cosim_plugin_create_component>(entry.address);
  const std::int32_t status =
      create(COSIM_PLUGIN_ABI_VERSION, json_text(parameters).c_str(), &plugin, error.data(),
             static_cast<std::uint32_t>(error.size()));
  check_plugin_created(p, entry, plugin.abi_version, status, error);
  if (plugin.destroy == nullptr) p.fail("symbol", entry.label() + " gave no destroy function");
  try {
    check_component(p, entry, plugin);
  } catch (const InputError&) {
    plugin.destroy(plugin.instance);  // no PluginComponent owns it yet
    throw;
  }
  // Reported as given: the scenario's mapping without its type.
  nlohmann::json reported = parameters;
  reported["library"] = entry.library;
  reported["symbol"] = entry.symbol;
  return std::make_unique<PluginComponent>(
      context.name,
      p.location(p.node("symbol")) + ": " + p.key_path("symbol") + ": " + entry.label(), plugin,
      std::move(reported));
}

}  // namespace cosim
