// cosim as a library: a program with its own controller type (pi_feedforward.hpp) and its
// own plant component type (gearbox.hpp), registered in cosim's default registries and
// named by type in the scenario files next to this file. It runs them and checks:
//  1. antenna_gearbox_pi.yaml (the custom types, gearbox n = 1, eta = 1, kff = 0) against
//     antenna_builtin_pid.yaml (the same loop with built-in types only): the same trace;
//     and the same closed-loop poles from the two controllers' linear laws;
//  2. gearbox_step.yaml (n = 3, eta = 0.9, open loop) against the closed form;
//  3. the feed-forward: with kff = 2 the first command is kff r + (Kp + Ki T) e.
// It prints what it compared and exits non-zero on a mismatch.
//
//   custom_controller [SCENARIO_DIR]     default: the folder of this file
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cosim/cosim.hpp"
#include "gearbox.hpp"
#include "pi_feedforward.hpp"

namespace {

bool all_ok = true;

void report(bool ok, const std::string& what) {
  std::printf("  %-4s %s\n", ok ? "ok" : "FAIL", what.c_str());
  all_ok = all_ok && ok;
}

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char text[256];
  std::snprintf(text, sizeof text, fmt, a, b, c);
  return text;
}

double peak_abs(const std::vector<double>& v) {
  double peak = 0.0;
  for (const double x : v) peak = std::max(peak, std::abs(x));
  return peak;
}

// Column a against b: the largest |a - b| and that difference over the column's peak |b|.
// NaN in both at the same row counts as equal (y_meas before the first sensor tick).
struct Difference {
  double abs = 0.0;
  double scaled = 0.0;
};
Difference difference(const std::vector<double>& a, const std::vector<double>& b) {
  Difference d;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) && std::isnan(b[i])) continue;
    const double e = std::abs(a[i] - b[i]);
    d.abs = std::isnan(e) ? INFINITY : std::max(d.abs, e);
  }
  const double peak = peak_abs(b);
  d.scaled = peak > 0.0 ? d.abs / peak : d.abs;
  return d;
}

// 1. The custom loop against the built-in one, column by column.
void compare_with_builtin(const std::filesystem::path& dir) {
  std::printf(
      "1. antenna_gearbox_pi.yaml (pi_feedforward kff = 0, gearbox n = 1, eta = 1)\n"
      "   against antenna_builtin_pid.yaml (pid, backward_euler, no gearbox)\n");
  cosim::ScenarioRun custom(cosim::load_scenario(dir / "antenna_gearbox_pi.yaml"));
  cosim::ScenarioRun builtin(cosim::load_scenario(dir / "antenna_builtin_pid.yaml"));
  cosim::MemoryLog a, b;
  custom.run({&a});
  builtin.run({&b});

  report(a.t_s == b.t_s, "the same " + std::to_string(b.t_s.size()) + " log times (exactly)");
  report(a.state_names == b.state_names, "the same states, in the same order");
  if (a.t_s != b.t_s || a.state_names != b.state_names) return;

  // The bound: 1e-12 of the column's peak, a relative bound per signal that does not blow
  // up where a signal crosses zero (the columns are rad, V, A: no common absolute scale).
  // The two runs should in fact agree bit for bit: x * 1.0 is exact, so the gearbox with
  // n = eta = 1 passes torque and speed unchanged; the PI does the pid's arithmetic in
  // the pid's order (P + I, I + (Ki T) e, with the pid's b0 = Ki T and b1 = 0 for
  // backward Euler); and CVODE, with no user Jacobian, sees the same right-hand side at
  // every evaluation. The bound leaves room for a reordering of the sums only.
  constexpr double kBound = 1e-12;
  std::vector<
      std::pair<std::string, std::pair<const std::vector<double>*, const std::vector<double>*>>>
      columns = {{"r", {&a.r, &b.r}},
                 {"y = rotor.theta", {&a.y, &b.y}},
                 {"y_meas", {&a.y_meas, &b.y_meas}},
                 {"u [V]", {&a.u, &b.u}}};
  for (std::size_t i = 0; i < a.state_names.size(); ++i) {
    columns.push_back({"state " + a.state_names[i], {&a.states[i], &b.states[i]}});
  }
  for (const auto& [name, pair] : columns) {
    const Difference d = difference(*pair.first, *pair.second);
    report(d.scaled <= kBound,
           name + format(": max |diff| = %.3g, / peak %.4g = %.3g (bound 1e-12)", d.abs,
                         peak_abs(*pair.second), d.scaled));
  }
  const cosim::RunEvaluation e = cosim::evaluate_run(custom);
  std::printf("     the custom run: overshoot %.2f %%, 5%% settling %.3f s, max |u| %.1f V\n",
              e.metrics.step.overshoot_pct, e.metrics.step.settling_time_5,
              e.metrics.step.max_abs_u);

  // The linear laws: PiFeedforward::control_law() against PidController's C(z).
  const auto pa = cosim::loop_poles(custom);
  const auto pb = cosim::loop_poles(builtin);
  report(pa.has_value() && pb.has_value(), "both controllers state a linear law");
  if (!pa || !pb) return;
  report(pa->poles.size() == pb->poles.size(),
         "closed loops of the same order (" + std::to_string(pb->poles.size()) + " poles)");
  // The poles are the roots of the same characteristic polynomial when the two C(z) agree.
  auto sorted = [](cosim::Roots roots) {
    std::sort(roots.begin(), roots.end(), [](const auto& x, const auto& y) {
      return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
    });
    return roots;
  };
  const cosim::Roots za = sorted(pa->poles), zb = sorted(pb->poles);
  double largest_diff = 0.0;
  for (std::size_t i = 0; i < za.size() && i < zb.size(); ++i) {
    largest_diff = std::max(largest_diff, std::abs(za[i] - zb[i]));
  }
  report(pa->poles.size() == pb->poles.size() && largest_diff <= 1e-12 && pa->stable(),
         format("closed-loop poles: max |z_custom - z_pid| = %.3g; largest |z| = %.12f vs %.12f",
                largest_diff, pa->largest_magnitude(), pb->largest_magnitude()));
}

// 2. The gearbox against the closed form of the open-loop torque step.
void check_gearbox_closed_form(const std::filesystem::path& dir) {
  std::printf(
      "2. gearbox_step.yaml (n = 3, eta = 0.9, T0 = 100 N m into J = 20, b = 240)\n"
      "   against the closed form of the reflected load J / (eta n^2), b / (eta n^2)\n");
  constexpr double n = 3.0, eta = 0.9, T0 = 100.0, J = 20.0, b = 240.0;
  cosim::ScenarioRun run(cosim::load_scenario(dir / "gearbox_step.yaml"));
  cosim::MemoryLog log;
  run.run({&log});
  const auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(
        std::find(log.state_names.begin(), log.state_names.end(), name) - log.state_names.begin());
  };
  const std::size_t iw = index("rotor.w"), itheta = index("rotor.theta");
  if (iw >= log.states.size() || itheta >= log.states.size()) {
    report(false, "the trace has the states rotor.w and rotor.theta");
    return;
  }
  const double tau = J / b;
  const double J_eq = J / (eta * n * n), b_eq = b / (eta * n * n);
  std::vector<double> w_in, w_out, theta;
  for (const double t : log.t_s) {
    const double rise = 1.0 - std::exp(-t / tau);
    w_in.push_back(T0 / b_eq * rise);  // the motor side sees J_eq, b_eq
    w_out.push_back(eta * n * T0 / b * rise);
    theta.push_back(eta * n * T0 / b * (t - tau * rise));
  }
  std::printf("     J_eq = %.6g kg m^2, b_eq = %.6g N m s/rad, tau = J/b = J_eq/b_eq = %.6g s\n",
              J_eq, b_eq, tau);
  // The bound: CVODE at rtol 1e-10, atol 1e-12 keeps the global error well under 1e-8 of
  // the peak; a gearbox that put eta or n on the wrong side would be off by 10 % or more.
  constexpr double kBound = 1e-8;
  const auto check = [&](const std::string& name, const std::vector<double>& simulated,
                         const std::vector<double>& expected) {
    const Difference d = difference(simulated, expected);
    report(d.scaled <= kBound,
           name + format(": end %.9g (closed form %.9g), max |diff| / peak = %.3g (bound 1e-8)",
                         simulated.back(), expected.back(), d.scaled));
  };
  check("y = gearbox.w_in [rad/s]", log.y, w_in);
  check("rotor.w [rad/s]", log.states[iw], w_out);
  check("rotor.theta [rad]", log.states[itheta], theta);
}

// 3. The feed-forward term, at the first tick (t = 0, y = 0, e = r = 1).
void check_feedforward(const std::filesystem::path& dir) {
  std::printf("3. antenna_gearbox_pi.yaml with --set controller.kff=2\n");
  constexpr double kff = 2.0, Kp = 100.0, Ki = 20.0, T = 0.05, r = 1.0;
  cosim::ScenarioRun run(
      cosim::load_scenario(dir / "antenna_gearbox_pi.yaml", {"controller.kff=2.0"}));
  cosim::MemoryLog log;
  run.run({&log});
  const double expected = kff * r + (Kp + Ki * T) * r;
  report(!log.u.empty() && log.t_s.front() == 0.0 && log.u.front() == expected,
         format("u(0) = %.12g, kff r + (Kp + Ki T) e = %.12g", log.u.front(), expected));
  report(!cosim::loop_poles(run).has_value(),
         "no linear law stated with kff != 0 (u = C(z) e + kff r is not error feedback)");
  const cosim::RunEvaluation e = cosim::evaluate_run(run);
  std::printf("     overshoot %.2f %%, 5%% settling %.3f s, max |u| %.1f V\n",
              e.metrics.step.overshoot_pct, e.metrics.step.settling_time_5,
              e.metrics.step.max_abs_u);
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : COSIM_EXAMPLE_DIR;
  try {
    cosim::Registries& registries = cosim::default_registries();
    registries.controllers.add("pi_feedforward", custom::make_pi_feedforward);
    registries.components.add("gearbox", custom::make_gearbox);

    compare_with_builtin(dir);
    check_gearbox_closed_form(dir);
    check_feedforward(dir);
  } catch (const std::exception& e) {
    std::cerr << "custom_controller: " << e.what() << "\n";
    return 1;
  }
  std::printf("custom_controller (cosim %s): %s\n", cosim::kVersion, all_ok ? "ok" : "FAILED");
  return all_ok ? 0 : 1;
}
