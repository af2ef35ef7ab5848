// Seed case 1 done by cosim's own designs (issue: controller design and discretization),
// against numbers from outside the engine: the seed references (scipy/Octave), the
// substitution formulas of the discretization methods worked by hand, the exact
// matrix-exponential recursion of the sampled loop, and the hold's phase lag omega T / 2.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "app/compare_command.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/analysis/run_metrics.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/seed_references.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;

namespace {

const std::string kScenarios = COSIM_SOURCE_DIR "/scenarios/antenna/";

const nlohmann::json& antenna_reference() { return test::seed_references().at("antenna"); }

using test::FinishedRun;

FinishedRun run_scenario(const std::string& file, const std::vector<std::string>& overrides = {}) {
  return test::run_to_end(kScenarios + file, overrides);
}

nlohmann::json compare(const std::string& file, const test::TempDir& dir) {
  std::ostringstream out;
  REQUIRE(compare_command({kScenarios + file, dir.path(), {}}, out) == 0);
  std::ifstream in(dir.path() / "compare.json");
  return nlohmann::json::parse(in);
}

const nlohmann::json& variant(const nlohmann::json& comparison, const std::string& label) {
  for (const auto& v : comparison.at("variants")) {
    if (v.at("variant") == label) return v;
  }
  FAIL("no variant '" << label << "'");
  return comparison;
}

}  // namespace

TEST_CASE("pole placement: K, kr and the closed-loop poles of the seed", "[scenarios][design]") {
  const FinishedRun r = run_scenario("pole_placement.yaml");
  const nlohmann::json c = controller_report(*r.run);
  const auto& ref = antenna_reference().at("pole_placement");
  for (std::size_t i = 0; i < 3; ++i) {
    // 1e-4 relative: the seed prints K to four decimals; the reference has full precision.
    CHECK(c.at("K").at(i).get<double>() == Approx(ref.at("K").at(i).get<double>()).epsilon(1e-4));
    CHECK(c.at("K").at(i).get<double>() == Approx(ref.at("K").at(i).get<double>()).epsilon(1e-9));
  }
  // kr = K1: the plant has an integrator, so unit DC gain needs kr equal to the theta gain.
  CHECK(c.at("kr").get<double>() == Approx(c.at("K").at(0).get<double>()).epsilon(1e-9));
  std::vector<double> poles;
  for (const auto& p : c.at("closed_loop_poles").at("re")) poles.push_back(p.get<double>());
  std::sort(poles.begin(), poles.end());
  const std::vector<double> desired{0.35, 0.45, 0.65};
  for (std::size_t i = 0; i < 3; ++i) CHECK(poles[i] == Approx(desired[i]).margin(1e-9));
  // The seed's spec: 5% settling time near 1 s (reference 0.9907 s).
  CHECK(r.metrics.step.settling_time_5 ==
        Approx(ref.at("hybrid_continuous_metrics").at("settling_time_5pct").get<double>())
            .epsilon(1e-3));
}

TEST_CASE("pole placement with a complex pair: the loop's eigenvalues are the poles asked for",
          "[scenarios][design]") {
  // 0.5 +- 0.3j (|z| = 0.583, about 31 deg per sample) and 0.2, as text in the file.
  const FinishedRun r = run_scenario(
      "pole_placement.yaml",
      {"controller.poles.0=0.5+0.3j", "controller.poles.1=0.5 - 0.3j", "controller.poles.2=0.2"});
  const nlohmann::json report = controller_report(*r.run);
  const nlohmann::json& loop = report.at("closed_loop_poles");
  std::vector<std::complex<double>> poles;
  for (std::size_t i = 0; i < 3; ++i) {
    poles.emplace_back(loop.at("re").at(i).get<double>(), loop.at("im").at(i).get<double>());
  }
  for (const std::complex<double> wanted :
       {std::complex<double>(0.5, 0.3), std::complex<double>(0.5, -0.3),
        std::complex<double>(0.2, 0.0)}) {
    const auto closest = *std::min_element(poles.begin(), poles.end(), [&](auto a, auto b) {
      return std::abs(a - wanted) < std::abs(b - wanted);
    });
    CHECK(std::abs(closest - wanted) < 1e-9);
  }
  CHECK(std::abs(r.metrics.step.steady_state_error) < 1e-6);  // kr: auto still holds

  // A complex pole without its conjugate cannot come from a real K.
  CHECK_THROWS_WITH(run_scenario("pole_placement.yaml", {"controller.poles.0=0.5+0.3j"}),
                    Catch::Contains("pole_placement.yaml") && Catch::Contains("conjugate"));
  CHECK_THROWS_WITH(run_scenario("pole_placement.yaml", {"controller.poles.0=0.5+0.3"}),
                    Catch::Contains("controller.poles") && Catch::Contains("0.5+0.3"));
}

TEST_CASE("lead controller: forward Euler unstable, backward Euler and Tustin stable and close",
          "[scenarios][design][compare]") {
  const test::TempDir dir;
  const nlohmann::json cmp = compare("lead_discretization.yaml", dir);
  // Coefficients by substitution into C(s) = Kc (s + 10)/(s + 80), Kc = 2000, T = 0.1:
  const double Kc = 2000.0, T = 0.1;
  struct Expected {
    const char* label;
    std::vector<double> num, den;
  };
  const std::vector<Expected> expected{
      // s = (z - 1)/T: Kc (z - 1 + 10 T)/(z - 1 + 80 T) = Kc z/(z + 7)
      {"method=forward_euler", {Kc, Kc * (10 * T - 1)}, {1.0, 80 * T - 1}},
      // s = (z - 1)/(T z): Kc ((1 + 10 T) z - 1)/((1 + 80 T) z - 1), made monic
      {"method=backward_euler",
       {Kc * (1 + 10 * T) / (1 + 80 * T), -Kc / (1 + 80 * T)},
       {1.0, -1.0 / (1 + 80 * T)}},
      // s = (2/T)(z - 1)/(z + 1): Kc ((2/T + 10) z - (2/T - 10))/((2/T + 80) z - (2/T - 80))
      {"method=tustin",
       {Kc * (2 / T + 10) / (2 / T + 80), -Kc * (2 / T - 10) / (2 / T + 80)},
       {1.0, -(2 / T - 80) / (2 / T + 80)}},
  };
  for (const Expected& e : expected) {
    const auto& c = variant(cmp, e.label).at("controller");
    for (std::size_t i = 0; i < 2; ++i) {
      // 1e-12 relative: the same rational arithmetic, rounded differently.
      CHECK(c.at("num").at(i).get<double>() == Approx(e.num[i]).epsilon(1e-12));
      CHECK(c.at("den").at(i).get<double>() == Approx(e.den[i]).epsilon(1e-12));
    }
  }
  CHECK_FALSE(variant(cmp, "method=forward_euler").at("stable").get<bool>());
  CHECK(variant(cmp, "method=forward_euler").at("diverging_trace").get<bool>());
  const auto& be = variant(cmp, "method=backward_euler");
  const auto& tu = variant(cmp, "method=tustin");
  CHECK(be.at("stable").get<bool>());
  CHECK(tu.at("stable").get<bool>());
  CHECK(variant(cmp, "analog baseline").at("stable").get<bool>());
  // "Close to each other": 5% settling times within 10% (0.767 s and 0.790 s here).
  const double be_settle = be.at("metrics").at("settling_time_5").get<double>();
  const double tu_settle = tu.at("metrics").at("settling_time_5").get<double>();
  CHECK(std::abs(be_settle - tu_settle) < 0.1 * tu_settle);
  // Output files of the comparison and of each variant.
  CHECK(std::filesystem::exists(dir.path() / "compare.csv"));
  for (const auto& v : cmp.at("variants")) {
    CHECK(std::filesystem::exists(dir.path() / v.at("folder").get<std::string>() / "trace.csv"));
  }
}

TEST_CASE("compare output does not depend on the number of threads", "[compare]") {
  const test::TempDir one, two;
  std::ostringstream out1, out2;
  REQUIRE(compare_command({kScenarios + "lead_discretization.yaml", one.path(), {}}, out1, 1) == 0);
  REQUIRE(compare_command({kScenarios + "lead_discretization.yaml", two.path(), {}}, out2, 2) == 0);
  const auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(read(one.path() / "compare.json") == read(two.path() / "compare.json"));
  CHECK(read(one.path() / "compare.csv") == read(two.path() / "compare.csv"));
}

TEST_CASE("sine tracking: the lag shrinks with T as the hold's omega T / 2 predicts",
          "[scenarios][design][compare]") {
  const test::TempDir dir;
  const nlohmann::json cmp = compare("sine_tracking.yaml", dir);
  const double omega = 1.0;  // rad/s, the scenario's set-point
  const std::vector<double> periods{0.1, 0.05, 0.01};
  std::vector<double> lag_deg;
  for (const double T : periods) {
    std::ostringstream label;
    label << "period=" << T;
    const auto& v = variant(cmp, label.str());
    lag_deg.push_back(v.at("metrics").at("phase_lag_deg").get<double>());
    // The same s-plane poles at every period: the loop keeps its amplitude.
    CHECK(v.at("metrics").at("amplitude_ratio").get<double>() == Approx(0.962).margin(0.005));
  }
  CHECK(lag_deg[0] > lag_deg[1]);
  CHECK(lag_deg[1] > lag_deg[2]);
  // The difference of the hold's lags, omega (T1 - T2)/2 in degrees; the rest of the lag
  // is the loop's own and does not change with T. 10%: the hold is only approximately a
  // delay of T/2 once the design adapts to T.
  for (std::size_t i = 1; i < periods.size(); ++i) {
    const double hold_difference = omega * (periods[0] - periods[i]) / 2 * 180 / std::numbers::pi;
    CHECK(lag_deg[0] - lag_deg[i] == Approx(hold_difference).epsilon(0.1));
  }
}

TEST_CASE("steady-state errors: zero for a step, non-zero for a ramp", "[scenarios][design]") {
  // Step: the plant's integrator gives type 1, zero error.
  const FinishedRun step = run_scenario("pole_placement.yaml");
  CHECK(std::abs(step.metrics.step.steady_state_error) < 1e-6);

  // Ramp r = t: the error settles at a constant. The exact sampled loop
  // x(k+1) = (Ad - Bd K) x(k) + Bd kr r(k), Ad and Bd by Eigen's expm, gives it.
  // The file with its step set-point swapped for the ramp (--set replaces scalars only).
  const test::TempDir dir;
  std::ifstream in(kScenarios + "pole_placement.yaml");
  std::string text(std::istreambuf_iterator<char>(in), {});
  const std::string step_line = "setpoint: {type: step, value: 1.0}";
  REQUIRE(text.find(step_line) != std::string::npos);
  text.replace(text.find(step_line), step_line.size(), "setpoint: {type: ramp, slope: 1.0}");
  const FinishedRun ramp = test::run_to_end(dir.write("ramp.yaml", text), {"duration=8"});
  const nlohmann::json c = controller_report(*ramp.run);
  const auto& ref = antenna_reference().at("plant");
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) M(i, j) = ref.at("A").at(i).at(j).get<double>();
    M(i, 3) = ref.at("B").at(i).get<double>();
  }
  const double T = 0.1;
  const Eigen::Matrix4d E = (M * T).exp();
  const Eigen::RowVector3d K(c.at("K").at(0).get<double>(), c.at("K").at(1).get<double>(),
                             c.at("K").at(2).get<double>());
  const double kr = c.at("kr").get<double>();
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int k = 0; k < 80; ++k) {
    const double u = -K.dot(x) + kr * (k * T);
    x = E.block<3, 3>(0, 0) * x + E.block<3, 1>(0, 3) * u;
  }
  const double error_at_8s = 8.0 - x[0];
  const MemoryLog& log = ramp.run->trace();
  // 1e-6: CVODE at rtol 1e-8 against the exact recursion.
  CHECK(log.r.back() - log.y.back() == Approx(error_at_8s).margin(1e-6));
  CHECK(error_at_8s > 0.1);  // a real, non-zero ramp error
}

TEST_CASE("a constant disturbance before the plant is scaled by 1/C(0)", "[scenarios][design]") {
  // C(s) = Kc (s + 10)/(s + 80) has C(0) = Kc/8; the plant 2/(s (s+10)(s+12.24)) has an
  // integrator, so a constant d added to the command moves theta by d / C(0) at rest.
  const double d = 1.0;  // V
  for (const std::string method : {"none", "tustin", "backward_euler"}) {
    const FinishedRun r = run_scenario(
        "lead_discretization.yaml", {"controller.discretize.method=" + method,
                                     "disturbances.inputs.v=" + std::to_string(d), "duration=8"});
    const double Kc = 2000.0;
    // Tustin and backward Euler keep the DC gain: C(z = 1) = C(s = 0).
    CHECK(r.metrics.step.steady_state_error == Approx(-d / (Kc / 8.0)).epsilon(1e-3));
  }
}
