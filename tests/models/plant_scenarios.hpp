// What the plant components' tests share: the seed's DC motor and its exact step response,
// open-loop scenarios written as text, and the errors and components a scenario builds.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cosim/engine/component.hpp"
#include "cosim/engine/memory_log.hpp"

namespace cosim::test {

// The seed's DC motor (scenarios/dc_motor/*.yaml): ohm, H, N m/A, kg m^2, N m s/rad.
constexpr double R = 10.0, L = 8.0e-3, k = 0.05, J = 3.5e-7, b = 1.0e-4;
// Its speed per volt, Gv(s) = k / ((L s + R)(J s + b) + k^2) = k / (a2 s^2 + a1 s + a0).
constexpr double a2 = L * J, a1 = L * b + R * J, a0 = R * b + k * k;

// The motor built from its parts (dc_motor + rotor), and the wires between them.
extern const std::string kMotorFromParts;
extern const std::string kMotorWires;

// An open-loop run of a unit step on the plant input `v` (the first), tight enough that
// two realizations of one model agree far below 1e-9: rtol 1e-13, and an atol below the
// smallest state's scale (the canonical form's x2 is w / 1.8e7, about 1e-6).
// `more_inputs`: further plant inputs (lines "    name: component.input"), driven by no
// signal, for component inputs that nothing else drives.
std::string open_loop(const std::string& components, const std::string& input,
                      const std::string& output, const std::string& connections = "[]",
                      const std::string& more_inputs = "");

// The trace of a run of the scenario `text` (written to plant.yaml), with --set overrides.
MemoryLog run_text(const std::string& text, const std::vector<std::string>& overrides = {});

// |a - b| <= 1e-9 max|b| at every log point (relative to the response's size: it starts at 0).
void check_same_trace(const std::vector<double>& actual, const std::vector<double>& expected);

// w(t) for v = 1 from rest, exactly: exp([A B; 0 0] t) [0; 0; 1] with the motor's own
// equations L di/dt = v - R i - k w, J dw/dt = k i - b w (states i, w).
std::vector<double> exact_speed(const std::vector<double>& t_s);

// 17 significant digits: the text that reads back as v.
std::string number(double v);

// The component `name` of a scenario's plant, built by the registry as a run builds it.
std::unique_ptr<Component> built(const std::string& text, const std::string& name);

// The message of the InputError that building the scenario throws ("" when none).
std::string error_of(const std::string& text);

// "plant.yaml:N: " for the first line of `text` holding `needle`, counted here.
std::string location_of(const std::string& text, const std::string& needle);

}  // namespace cosim::test
