// Seed case 2, the discrete-time scenarios (scenarios/discrete), against numbers from
// outside the engine: the seed's closed forms with exact coefficients (docs/seed-cases.md) and
// the sequences of tests/data/seed-references.json (scipy/Octave).
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cosim/analysis/comparison.hpp"
#include "cosim/analysis/discrete_analysis.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/seed_references.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using nlohmann::json;

namespace {

const std::string kScenarios = COSIM_SOURCE_DIR "/scenarios/discrete/";

const json& seed() { return test::seed_references().at("discrete"); }

// The scenario run once, its trace kept.
test::FinishedRun run_scenario(const std::string& file,
                               const std::vector<std::string>& overrides = {}) {
  return test::run_to_end(kScenarios + file, overrides);
}

void check_sequence(const std::vector<double>& actual, const json& expected, double tol) {
  REQUIRE(actual.size() >= expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    INFO("k = " << k);
    CHECK(actual[k] == Approx(expected[k].get<double>()).margin(tol));
  }
}

std::vector<double> numbers(const json& j) { return j.get<std::vector<double>>(); }

std::vector<double> numbers(const Eigen::VectorXd& v) { return {v.begin(), v.end()}; }

// A residue of a forced response: the term of `pole` (real), its residues (real parts).
std::vector<double> residues_at(const DiscreteResponse& response, double pole) {
  REQUIRE(response.forced);
  for (const PoleTerm& t : response.forced->y_over_z.terms) {
    if (std::abs(t.pole.real() - pole) < 1e-9) {
      std::vector<double> r;
      for (const auto& c : t.residues) {
        CHECK(std::abs(c.imag()) < 1e-12);
        r.push_back(c.real());
      }
      return r;
    }
  }
  FAIL("no pole at " << pole);
  return {};
}

}  // namespace

TEST_CASE("ramp_response: the recursion of 4 y(k+2) - 3 y(k) = u(k) under u(k) = k", "[discrete]") {
  const auto r = run_scenario("ramp_response.yaml");
  const MemoryLog& log = r.trace;
  REQUIRE(log.y.size() == 21);  // k = 0..20
  REQUIRE(log.state_names == std::vector<std::string>{"k"});
  const json& c1 = seed().at("C1_ramp");
  check_sequence(log.y, c1.at("y_recursion_k0_10"), 1e-12);
  // The exact closed form, with a = sqrt(3)/2, for every k = 0..20.
  const double a = std::sqrt(3.0) / 2.0;
  const double c_plus = c1.at("closed_form_coeffs").at("c_plus");
  const double c_minus = c1.at("closed_form_coeffs").at("c_minus");
  for (int k = 0; k <= 20; ++k) {
    INFO("k = " << k);
    CHECK(log.states[0][k] == k);
    CHECK(log.t_s[k] == k);  // no period: time in samples
    CHECK(log.u[k] == k);
    const double exact = c_plus * std::pow(a, k) + c_minus * std::pow(-a, k) - 8.0 + k;
    CHECK(log.y[k] == Approx(exact).margin(1e-9));
  }
}

TEST_CASE("ramp_response analysis: residues of Y(z)/z, the seed's formula and its split",
          "[discrete][analyze]") {
  const ScenarioRun run(load_scenario(kScenarios + "ramp_response.yaml"));
  const DiscreteAnalysis a = analyze_discrete(run);
  CHECK(numbers(a.plant.den) == std::vector<double>{1.0, 0.0, -0.75});
  CHECK(numbers(a.plant.num) == std::vector<double>{0.25});
  CHECK(numbers(a.delay.u_coefficients) == std::vector<double>{0.0, 0.0, 0.25});
  CHECK(numbers(a.forward.y_coefficients) == std::vector<double>{1.0, 0.0, -0.75});
  CHECK(a.realizes);
  REQUIRE(a.input);
  CHECK(a.input->input.kind == DiscreteInput::Kind::ramp);

  REQUIRE(a.response);
  const DiscreteResponse& y = *a.response;
  const json& c1 = seed().at("C1_ramp").at("closed_form_coeffs");
  const double pole = c1.at("pole");
  REQUIRE(residues_at(y, pole).size() == 1);
  CHECK(residues_at(y, pole)[0] == Approx(c1.at("c_plus").get<double>()).margin(1e-12));
  CHECK(residues_at(y, -pole)[0] == Approx(c1.at("c_minus").get<double>()).margin(1e-12));
  // z = 1 twice: -8 / (z - 1) + 1 / (z - 1)^2, the particular solution k - 8.
  const std::vector<double> at_one = residues_at(y, 1.0);
  REQUIRE(at_one.size() == 2);
  CHECK(at_one[0] == Approx(-8.0).margin(1e-12));
  CHECK(at_one[1] == Approx(1.0).margin(1e-12));
  const ModalResponse& closed = y.output.closed_form;
  CHECK(format_response(closed) == "y(k) = 8.0415 * 0.8660^k - 0.0415 * (-0.8660)^k - 8 + 1 * k");
  CHECK(format_response(transient_part(closed), "y_tr") ==
        "y_tr(k) = 8.0415 * 0.8660^k - 0.0415 * (-0.8660)^k");
  CHECK(format_response(steady_state_part(closed), "y_ss") == "y_ss(k) = -8 + 1 * k");
  CHECK(y.output.max_difference < 1e-12);
  check_sequence(y.output.closed_form_samples, seed().at("C1_ramp").at("y_recursion_k0_10"), 1e-12);
}

TEST_CASE("free_and_forced: the trace is the free plus the forced response of the seed",
          "[discrete]") {
  const auto r = run_scenario("free_and_forced.yaml");
  const MemoryLog& log = r.trace;
  REQUIRE(log.y.size() == 21);
  REQUIRE(log.state_names == std::vector<std::string>{"k", "x1", "x2"});
  for (int k = 0; k <= 20; ++k) {
    INFO("k = " << k);
    const double alt = k % 2 == 0 ? 1.0 : -1.0;
    const double free_y = std::pow(0.5, k) + 4.0 * std::pow(2.0, k);
    const double forced = -2.0 * alt + 4.0 / 3.0 * std::pow(0.5, k) + 2.0 / 3.0 * std::pow(2.0, k);
    CHECK(log.u[k] == alt);
    CHECK(log.y[k] == Approx(free_y + forced).epsilon(1e-12));
    // x(k) = A^k x0 + forced states: x1 = 0.5^k + 2 sum 0.5^(k-1-i) (-1)^i, x2 likewise.
    CHECK(log.states[1][k] == Approx(std::pow(0.5, k) + 4.0 / 3.0 * (std::pow(0.5, k) - alt))
                                  .epsilon(1e-12)
                                  .margin(1e-12));
  }
}

TEST_CASE("free_and_forced analysis: both closed forms, G(z), and no split for pole 2",
          "[discrete][analyze]") {
  const ScenarioRun run(load_scenario(kScenarios + "free_and_forced.yaml"));
  const DiscreteAnalysis a = analyze_discrete(run);
  const std::vector<double> num = numbers(a.plant.num);  // through det(zI - A + B C)
  REQUIRE(num.size() == 2);
  CHECK(num[0] == Approx(4.0));
  CHECK(num[1] == Approx(-5.0));
  const std::vector<double> den = numbers(a.plant.den);
  REQUIRE(den.size() == 3);
  CHECK(den[1] == Approx(-2.5));
  CHECK(den[2] == Approx(1.0));
  const json& c2 = seed().at("C2_state_space");
  REQUIRE(a.free);
  check_sequence(a.free->output.sequence, c2.at("y_free_k0_10"), 1e-9);
  check_sequence(a.free->output.closed_form_samples, c2.at("y_free_formula"), 1e-9);
  CHECK(format_response(a.free->output.closed_form) == "y(k) = 4 * 2.0000^k + 1 * 0.5000^k");
  REQUIRE(a.response);
  const DiscreteResponse& forced = *a.response;
  check_sequence(forced.output.sequence, c2.at("y_forced_k0_10"), 1e-9);
  check_sequence(forced.output.closed_form_samples, c2.at("y_forced_formula"), 1e-9);
  CHECK(forced.output.max_difference < 1e-6);
  CHECK(residues_at(forced, 2.0)[0] == Approx(2.0 / 3.0).margin(1e-12));
  CHECK(residues_at(forced, -1.0)[0] == Approx(-2.0).margin(1e-12));
  CHECK(residues_at(forced, 0.5)[0] == Approx(4.0 / 3.0).margin(1e-12));
  CHECK(forced.output.closed_form.no_split_reason);  // the pole 2 never dies out
  CHECK(a.realizes);
  // States: free x = (0.5^k, 2 * 2^k); forced (worked by hand from x(k+1) = A x + B (-1)^k):
  // x1 = 4/3 (0.5^k - (-1)^k), x2 = 1/3 (2^k - (-1)^k).
  const std::vector<CheckedClosedForm>& free_x = a.free->states;
  REQUIRE(free_x.size() == 2);
  CHECK(format_response(free_x[0].closed_form, free_x[0].name) == "x1(k) = 1 * 0.5000^k");
  CHECK(format_response(free_x[1].closed_form, free_x[1].name) == "x2(k) = 2 * 2.0000^k");
  const std::vector<CheckedClosedForm>& forced_x = forced.states;
  REQUIRE(forced_x.size() == 2);
  for (std::size_t k = 0; k <= 20; ++k) {
    INFO("k = " << k);
    const double alt = k % 2 == 0 ? 1.0 : -1.0;
    const double kd = static_cast<double>(k);
    CHECK(forced_x[0].sequence[k] == Approx(4.0 / 3.0 * (std::pow(0.5, kd) - alt)).margin(1e-12));
    CHECK(forced_x[1].closed_form_samples[k] ==
          Approx((std::pow(2.0, kd) - alt) / 3.0).epsilon(1e-12).margin(1e-12));
  }
  for (const auto* x : {&free_x, &forced_x}) {
    for (const CheckedClosedForm& state : *x) CHECK(state.max_difference < 1e-6);
  }
}

TEST_CASE("deadbeat_first_order: W = 1/z gives (z - 0.9)/(z - 1) and y(k) = r(k-1)", "[discrete]") {
  const auto r = run_scenario("deadbeat_first_order.yaml");
  const json& c = r.run->controller_description();
  CHECK(numbers(c.at("num")) == std::vector<double>{1.0, -0.9});
  CHECK(numbers(c.at("den")) == std::vector<double>{1.0, -1.0});
  const MemoryLog& log = r.trace;
  REQUIRE(log.y.size() == 21);  // 2 s at 0.1 s
  check_sequence(log.y, seed().at("C3_deadbeat").at("P1_C_pi").at("y_step_k0_10"), 1e-12);
  CHECK(log.t_s[3] == Approx(0.3));
  CHECK(log.states[0][3] == 3.0);
}

TEST_CASE("deadbeat_first_order: W = 0.9/z gives C = 0.9 and y(k) = 0.9 r(k-1)", "[discrete]") {
  const auto r = run_scenario("deadbeat_first_order.yaml", {"controller.closed_loop.num.0=0.9"});
  const json& c = r.run->controller_description();
  REQUIRE(numbers(c.at("num")).size() == 1);
  CHECK(c.at("num")[0].get<double>() == Approx(0.9));
  CHECK(numbers(c.at("den")) == std::vector<double>{1.0});
  check_sequence(r.trace.y, seed().at("C3_deadbeat").at("P1_C_const").at("y_step_k0_10"), 1e-12);
}

TEST_CASE("deadbeat_first_order compare: both controllers, stable, one meets the specs",
          "[discrete][compare]") {
  const std::string file = kScenarios + "deadbeat_first_order.yaml";
  const Scenario base = load_scenario(file);
  const std::vector<CompareVariant> variants =
      compare_variants(base, ScenarioRun(base).has_analog_baseline());
  REQUIRE(variants.size() == 2);  // a discrete plant has no analog baseline
  const std::vector<VariantResult> results = run_variants(file, {}, variants);
  for (const VariantResult& v : results) CHECK(v.stable());
  // W = 0.9/z leaves 10% of the step; W = 1/z none (seed case 3).
  CHECK(metric_or_nan(results[0], "steady_state_error") == Approx(0.1).margin(1e-12));
  CHECK(metric_or_nan(results[1], "steady_state_error") == Approx(0.0).margin(1e-12));
}

TEST_CASE("deadbeat_second_order: y(k) = r(k-2) by C = (z^2 - z + 0.09)/(z^2 - 1)", "[discrete]") {
  const auto r = run_scenario("deadbeat_second_order.yaml");
  const json& ref = seed().at("C3_deadbeat").at("P2");
  const json& c = r.run->controller_description();
  const std::vector<double> num = numbers(c.at("num")), den = numbers(c.at("den"));
  REQUIRE(num.size() == 3);
  REQUIRE(den.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(num[i] == Approx(ref.at("C_num")[i].get<double>()).margin(1e-12));
    CHECK(den[i] == Approx(ref.at("C_den")[i].get<double>()).margin(1e-12));
  }
  check_sequence(r.trace.y, ref.at("y_step_k0_10"), 1e-12);
  check_sequence(r.trace.u, ref.at("u_step_k0_10"), 1e-12);
  for (std::size_t k = 2; k <= 20; ++k) CHECK(r.trace.y[k] == Approx(1.0).margin(1e-12));

  const DiscreteAnalysis a = analyze_discrete(*r.run);
  REQUIRE(a.response);
  REQUIRE(a.control);
  CHECK(a.response->output.max_difference < 1e-12);
  CHECK(a.control->output.max_difference < 1e-12);
  check_sequence(a.control->output.closed_form_samples, ref.at("u_step_k0_10"), 1e-12);
}

TEST_CASE("discrete plant errors name the file, line, key and reason", "[discrete][errors]") {
  const test::TempDir dir;
  const auto load = [&](const std::string& plant, const std::string& rest = "") {
    const std::string text =
        "name: bad\nduration: 5\nplant:\n  discrete:\n" + plant + "setpoint: 1\n" + rest;
    return ScenarioRun(load_scenario(dir.write("bad.yaml", text)));
  };
  const std::string tf = "    transfer_function: {num: [1], den: [1, -0.5]}\n";
  CHECK_THROWS_WITH(load("    transfer_function: {num: [1, 0, 0], den: [1, -0.5]}\n"),
                    Catch::Contains("bad.yaml:5: plant.discrete.transfer_function.num") &&
                        Catch::Contains("improper"));
  CHECK_THROWS_WITH(load("    difference_equation: {form: forward, y: [1, -0.5], u: [1, 0, 0]}\n"),
                    Catch::Contains("bad.yaml:5: plant.discrete.difference_equation.u"));
  CHECK_THROWS_WITH(load("    difference_equation: {form: sideways, y: [1], u: [1]}\n"),
                    Catch::Contains("plant.discrete.difference_equation.form: unknown form"));
  CHECK_THROWS_WITH(load(tf + "    colour: red\n"),
                    Catch::Contains("bad.yaml:6: plant.discrete.colour"));
  CHECK_THROWS_WITH(load("    state_space: {A: [[1, 0], [0, 1]], B: [1], C: [1, 0]}\n"),
                    Catch::Contains("plant.discrete.state_space.B: must be one column of 2"));
  CHECK_THROWS_WITH(load(tf, "controller: {type: transfer_function, num: [1, 0], den: [1]}\n"),
                    Catch::Contains("bad.yaml:7: controller") && Catch::Contains("improper"));
  CHECK_THROWS_WITH(load(tf, "controller: {type: lqg, Q: 1}\n"),
                    Catch::Contains("controller.type: unknown controller type 'lqg'"));
  CHECK_THROWS_WITH(load(tf, "controller: {type: state_feedback, states: [x1], K: [1], kr: 1}\n"),
                    Catch::Contains("controller.states: 'x1' is not a plant state"));
  CHECK_THROWS_WITH(
      load("    transfer_function: {num: [1, 0], den: [1, -0.5]}\n",
           "controller: {type: transfer_function, num: [1], den: [1]}\n"),
      Catch::Contains("plant.discrete.transfer_function.num") && Catch::Contains("feedthrough"));
  CHECK_THROWS_WITH(load(tf, "log_period: 0.1\n"), Catch::Contains("log_period: does not apply"));
}

TEST_CASE("geometric and impulse inputs of a discrete run, and their closed forms",
          "[discrete][analyze]") {
  const test::TempDir dir;
  const auto scenario = [&](const std::string& setpoint) {
    return load_scenario(dir.write("g.yaml",
                                   "name: g\nduration: 20\nplant:\n  discrete:\n"
                                   "    transfer_function: {num: [1], den: [1, -0.5]}\n"
                                   "setpoint: " +
                                       setpoint + "\n"));
  };
  // y(k+1) = 0.5 y(k) + u(k) from rest, u = 0.8^k: y(k) = (0.8^k - 0.5^k) / 0.3.
  ScenarioRun geometric(scenario("{type: geometric, ratio: 0.8}"));
  MemoryLog geometric_trace, impulse_trace;
  geometric.run({&geometric_trace});
  const DiscreteAnalysis a = analyze_discrete(geometric);
  REQUIRE(a.input);
  CHECK(a.input->input.kind == DiscreteInput::Kind::geometric);
  CHECK(a.input->input.parameter == Approx(0.8));
  REQUIRE(a.response);
  for (int k = 0; k <= 20; ++k) {
    INFO("k = " << k);
    const double exact = (std::pow(0.8, k) - std::pow(0.5, k)) / 0.3;
    CHECK(geometric_trace.y[k] == Approx(exact).margin(1e-12));
    CHECK(a.response->output.closed_form_samples[static_cast<std::size_t>(k)] ==
          Approx(exact).margin(1e-12));
  }
  // A Kronecker delta of area 2 at k = 3: y(k) = 2 * 0.5^(k-4) from k = 4.
  ScenarioRun impulse(scenario("{type: impulse, area: 2, time: 3}"));
  impulse.run({&impulse_trace});
  for (int k = 0; k <= 20; ++k) {
    INFO("k = " << k);
    CHECK(impulse_trace.r[k] == (k == 3 ? 2.0 : 0.0));
    CHECK(impulse_trace.y[k] == Approx(k < 4 ? 0.0 : 2.0 * std::pow(0.5, k - 4)).margin(1e-15));
  }
  CHECK_THROWS_WITH(ScenarioRun(scenario("{type: impulse, time: 2.5}")),
                    Catch::Contains("setpoint") && Catch::Contains("not a sample time"));
}
