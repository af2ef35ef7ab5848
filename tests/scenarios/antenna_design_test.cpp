// Seed case 1 done by cosim's own designs (issue: controller design and discretization),
// against numbers from outside the engine: the seed references (scipy/Octave), the
// substitution formulas of the discretization methods worked by hand, the exact
// matrix-exponential recursion of the sampled loop, and the hold's phase lag omega T / 2.
#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "cosim/analysis/cascade_loop_gains.hpp"
#include "cosim/analysis/comparison.hpp"
#include "cosim/analysis/final_value.hpp"
#include "cosim/analysis/loop_gain.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/analysis/multirate_poles.hpp"
#include "cosim/analysis/operating_point.hpp"
#include "cosim/analysis/run_metrics.hpp"
#include "cosim/analysis/stability.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/text.hpp"
#include "cosim/lti/polynomial.hpp"
#include "tests/scenarios/broken_loop.hpp"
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

// The comparison of the file's variants, as `cosim compare` runs it, in memory.
struct Comparison {
  std::vector<CompareVariant> variants;
  std::vector<VariantResult> results;  // at the variants' index
};

Comparison compare(const std::string& file, unsigned threads = 0) {
  const Scenario base = load_scenario(kScenarios + file);
  Comparison c{compare_variants(base, ScenarioRun(base).has_analog_baseline()), {}};
  ComparisonOptions options;
  options.threads = threads;
  c.results = run_variants(kScenarios + file, {}, c.variants, options);
  return c;
}

const VariantResult& variant(const Comparison& comparison, const std::string& label) {
  for (std::size_t i = 0; i < comparison.variants.size(); ++i) {
    if (comparison.variants[i].label == label) return comparison.results[i];
  }
  FAIL("no variant '" << label << "'");
  return comparison.results.front();
}

// The metrics of a variant that ran.
const RunMetrics& metrics(const VariantResult& result) {
  REQUIRE(result.run);
  return result.run->evaluation.metrics;
}

// Equal to the bit, NaN included.
bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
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

TEST_CASE("pole placement with a computation delay: the sampled model predicts the run",
          "[scenarios][design][delay]") {
  // K is placed on the delay-free ZOH model; the command then reaches the hold 50 ms after
  // the sample. The loop the analysis reports is eig(Ad - Bd K) on the sampled model with
  // the held command v(k-1) as a fourth state (K 0 on it); run as a recursion with
  // u = -K x + kr r, it must give the integrated trace at every tick.
  const FinishedRun r = run_scenario("pole_placement.yaml", {"controller.delay=0.05"});
  const LinearLoop& loop = r.run->linear_loop();
  REQUIRE(loop.zoh);
  REQUIRE(loop.feedback_gain);
  const StateSpace& d = *loop.zoh;
  REQUIRE(d.states() == 4);
  const nlohmann::json c = controller_report(*r.run);
  const double kr = c.at("kr").get<double>();
  Eigen::RowVectorXd K = Eigen::RowVectorXd::Zero(4);
  K.head(3) = *loop.feedback_gain;

  const LoopPoles poles = *loop_poles(*r.run);
  REQUIRE(poles.poles.size() == 4);
  const Eigen::VectorXcd by_hand = Eigen::MatrixXd(d.A - d.B * K).eigenvalues();
  for (const auto& p : by_hand) {
    INFO("pole " << p);
    CHECK(std::any_of(poles.poles.begin(), poles.poles.end(),
                      [&](const auto& q) { return std::abs(q - p) < 1e-9; }));
  }
  // Not the poles placed without the delay (0.35, 0.45, 0.65 and the held command's 0).
  CHECK(std::none_of(poles.poles.begin(), poles.poles.end(),
                     [](const auto& q) { return std::abs(q - 0.65) < 1e-3; }));

  const MemoryLog& log = r.trace;
  const auto ticks_apart =
      static_cast<std::size_t>(std::lround(0.1 / r.run->scenario().log_period_s));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
  double worst = 0.0;
  for (std::size_t k = 0; k * ticks_apart < log.y.size(); ++k) {
    const double y = (d.C * x)(0);
    worst = std::max(worst, std::abs(y - log.y[k * ticks_apart]));
    x = d.A * x + d.B * (kr * 1.0 - (K * x)(0));
  }
  INFO("largest difference " << worst << " rad");
  CHECK(worst <= 1e-6);  // of the 1 rad step: CVODE's tolerances
}

TEST_CASE("lead controller: forward Euler unstable, backward Euler and Tustin stable and close",
          "[scenarios][design][compare]") {
  const Comparison cmp = compare("lead_discretization.yaml");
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
    const nlohmann::json& c = variant(cmp, e.label).controller;
    for (std::size_t i = 0; i < 2; ++i) {
      // 1e-12 relative: the same rational arithmetic, rounded differently.
      CHECK(c.at("num").at(i).get<double>() == Approx(e.num[i]).epsilon(1e-12));
      CHECK(c.at("den").at(i).get<double>() == Approx(e.den[i]).epsilon(1e-12));
    }
  }
  CHECK_FALSE(variant(cmp, "method=forward_euler").stable());
  CHECK(variant(cmp, "method=forward_euler").stability.diverging_trace());
  const VariantResult& be = variant(cmp, "method=backward_euler");
  const VariantResult& tu = variant(cmp, "method=tustin");
  CHECK(be.stable());
  CHECK(tu.stable());
  CHECK(variant(cmp, "analog baseline").stable());
  // "Close to each other": 5% settling times within 10% (0.767 s and 0.790 s here).
  const double be_settle = metrics(be).step.settling_time_5;
  const double tu_settle = metrics(tu).step.settling_time_5;
  CHECK(std::abs(be_settle - tu_settle) < 0.1 * tu_settle);
}

TEST_CASE("compare results do not depend on the number of threads", "[compare]") {
  const Comparison one = compare("lead_discretization.yaml", 1);
  const Comparison two = compare("lead_discretization.yaml", 2);
  REQUIRE(one.results.size() == two.results.size());
  for (std::size_t i = 0; i < one.results.size(); ++i) {
    const VariantResult& a = one.results[i];
    const VariantResult& b = two.results[i];
    INFO(one.variants[i].label);
    CHECK(one.variants[i].label == two.variants[i].label);
    REQUIRE(a.run.has_value() == b.run.has_value());
    CHECK(a.failure == b.failure);
    CHECK(a.stability.diverging_trace() == b.stability.diverging_trace());
    CHECK(a.controller == b.controller);
    CHECK(a.stability.to_json() == b.stability.to_json());
    const auto poles = [](const VariantResult& r) {
      return r.stability.loop ? r.stability.loop->to_json() : nlohmann::json(nullptr);
    };
    CHECK(poles(a) == poles(b));
    if (!a.run) continue;
    for (const std::string& name : reported_metric_names(a.run->evaluation.metrics)) {
      INFO(name);
      CHECK(same_bits(metric_value(a.run->evaluation.metrics, name),
                      metric_value(b.run->evaluation.metrics, name)));
    }
    const auto& va = a.run->evaluation.verdicts;
    const auto& vb = b.run->evaluation.verdicts;
    REQUIRE(va.size() == vb.size());
    for (std::size_t k = 0; k < va.size(); ++k) {
      CHECK(same_bits(va[k].value, vb[k].value));
      CHECK(va[k].pass == vb[k].pass);
    }
    CHECK(a.run->stats.integrator.steps == b.run->stats.integrator.steps);
    CHECK(a.run->stats.integrator.rhs_evals == b.run->stats.integrator.rhs_evals);
    CHECK(a.run->stats.integrator.reinits == b.run->stats.integrator.reinits);
    CHECK(a.run->stats.controller_ticks == b.run->stats.controller_ticks);
  }
}

TEST_CASE("sine tracking: the lag shrinks with T as the hold's omega T / 2 predicts",
          "[scenarios][design][compare]") {
  const Comparison cmp = compare("sine_tracking.yaml");
  const double omega = 1.0;  // rad/s, the scenario's set-point
  const std::vector<double> periods{0.1, 0.05, 0.01};
  std::vector<double> lag_deg;
  for (const double T : periods) {
    std::ostringstream label;
    label << "period=" << T;
    const RunMetrics& m = metrics(variant(cmp, label.str()));
    lag_deg.push_back(m.tracking.phase_lag_deg);
    // The same s-plane poles at every period: the loop keeps its amplitude.
    CHECK(m.tracking.amplitude_ratio == Approx(0.962).margin(0.005));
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
  const MemoryLog& log = ramp.trace;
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

TEST_CASE("a continuous controller takes complex zeros and poles as conjugate pairs",
          "[scenarios][design]") {
  // C(s) = 2000 (s + 1 - 2j)(s + 1 + 2j) / ((s + 10 - 10j)(s + 10 + 10j))
  //      = 2000 (s^2 + 2 s + 5) / (s^2 + 20 s + 200), expanded by hand.
  const test::TempDir dir;
  const std::string text = test::read_text(kScenarios + "lead_discretization.yaml");
  const auto with_controller = [&](const std::string& name, const std::string& c_of_s) {
    std::string changed = text;
    const std::string given =
        "  zeros: [-10.0]         # rad/s\n  poles: [-80.0]         # rad/s\n  gain: 2000.0";
    REQUIRE(changed.find(given) != std::string::npos);
    changed.replace(changed.find(given), given.size(), c_of_s);
    return dir.write(name, changed);
  };
  const ScenarioRun by_roots(load_scenario(with_controller(
      "roots.yaml",
      "  zeros: [\"-1+2j\", \"-1-2j\"]\n  poles: [\"-10-10j\", \"-10+10j\"]\n  gain: 2000.0")));
  const ScenarioRun by_polynomials(load_scenario(with_controller(
      "polynomials.yaml", "  num: [2000.0, 4000.0, 10000.0]\n  den: [1.0, 20.0, 200.0]")));
  const TransferFunction& a = *by_roots.linear_loop().controller;
  const TransferFunction& b = *by_polynomials.linear_loop().controller;
  REQUIRE(a.num.size() == b.num.size());
  REQUIRE(a.den.size() == b.den.size());
  for (Eigen::Index i = 0; i < a.num.size(); ++i)
    CHECK(a.num[i] == Approx(b.num[i]).epsilon(1e-12));
  for (Eigen::Index i = 0; i < a.den.size(); ++i)
    CHECK(a.den[i] == Approx(b.den[i]).epsilon(1e-12));
  // A complex pole without its conjugate has no real C(s): refused when the controller is
  // built.
  CHECK_THROWS_WITH(ScenarioRun(load_scenario(with_controller(
                        "lone.yaml", "  poles: [\"-10+10j\", -80]\n  gain: 2000.0"))),
                    Catch::Contains("controller.poles: -10+10j has no conjugate -10-10j"));
}

namespace {

// `file` of scenarios/antenna with `from` replaced by `to` (once, required), written to dir.
std::string variant(const test::TempDir& dir, const std::string& file, const std::string& from,
                    const std::string& to) {
  std::string text = test::read_text(kScenarios + file);
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return dir.write(file, text).string();
}

}  // namespace

TEST_CASE("observer feedback from the angle alone is full-state feedback once it knows the start",
          "[scenarios][design][observer]") {
  const test::TempDir dir;
  // The shipped file starts the antenna at 0.2 rad and the observer at 0.
  const std::string knowing =
      variant(dir, "observer_feedback.yaml", "initial_estimate: {rotor.theta: 0.0}",
              "initial_estimate: {rotor.theta: 0.2}");
  const std::string full_state =
      variant(dir, "pole_placement.yaml", "initial_state: {rotor.theta: 0.0,",
              "initial_state: {rotor.theta: 0.2,");
  const FinishedRun observed = test::run_to_end(knowing);
  const FinishedRun full = test::run_to_end(full_state);
  // The same K, and the estimation error stays 0: the same trace at every log point.
  REQUIRE(observed.trace.t_s == full.trace.t_s);
  for (std::size_t i = 0; i < full.trace.t_s.size(); ++i) {
    CHECK(observed.trace.y[i] == Approx(full.trace.y[i]).epsilon(1e-9).margin(1e-12));
    CHECK(observed.trace.u[i] == Approx(full.trace.u[i]).epsilon(1e-9).margin(1e-9));
  }
  // The design: the observer's error poles are the ones asked for.
  const nlohmann::json controller = controller_report(*observed.run);
  const nlohmann::json& poles = controller.at("observer").at("poles");
  std::vector<double> re = poles.at("re").get<std::vector<double>>();
  std::sort(re.begin(), re.end());
  CHECK(re[0] == Approx(0.1).margin(1e-9));
  CHECK(re[1] == Approx(0.15).margin(1e-9));
  CHECK(re[2] == Approx(0.2).margin(1e-9));

  // Starting from a wrong estimate the response differs at first. Once the estimation
  // error (poles 0.1 to 0.2) has died out, what is left of the difference decays with the
  // loop's slowest pole, 0.65 per tick: from 2 s to 3 s by 0.65^10.
  const FinishedRun shipped = run_scenario("observer_feedback.yaml");
  REQUIRE(shipped.trace.t_s == full.trace.t_s);
  const auto largest_gap_from = [&](double from_s) {
    double gap = 0.0;
    for (std::size_t i = 0; i < full.trace.t_s.size(); ++i) {
      if (full.trace.t_s[i] >= from_s) {
        gap = std::max(gap, std::abs(shipped.trace.y[i] - full.trace.y[i]));
      }
    }
    return gap;
  };
  CHECK(largest_gap_from(0.0) > 1e-2);  // rad
  CHECK(largest_gap_from(3.0) / largest_gap_from(2.0) == Approx(std::pow(0.65, 10)).epsilon(0.02));
}

namespace {

// observer_feedback.yaml with the observer in `form`.
ScenarioRun observer_scenario(const std::string& form) {
  return ScenarioRun(load_scenario(COSIM_SOURCE_DIR "/scenarios/antenna/observer_feedback.yaml",
                                   {"controller.observer.form=" + form}));
}

// Against the six real poles observer_feedback.yaml places: the design's and the observer's.
void check_placed_poles(const Roots& roots, double margin) {
  std::vector<double> re;
  for (const std::complex<double>& p : roots) {
    CHECK(std::abs(p.imag()) < margin);
    re.push_back(p.real());
  }
  std::sort(re.begin(), re.end());
  const std::vector<double> asked{0.1, 0.15, 0.2, 0.35, 0.45, 0.65};
  REQUIRE(re.size() == asked.size());
  for (std::size_t i = 0; i < asked.size(); ++i) CHECK(re[i] == Approx(asked[i]).margin(margin));
}

}  // namespace

TEST_CASE("an observer-based loop's poles are the state feedback's and the observer's",
          "[scenarios][design][observer]") {
  // The separation principle: over [x; x_hat] the sampled loop's eigenvalues are those of
  // Ad - Bd K, placed at 0.35, 0.45, 0.65, and of the error matrix, placed at 0.1, 0.15,
  // 0.2 (Franklin, Powell & Workman 8.3), in either form.
  for (const std::string form : {"current", "predictive"}) {
    INFO("form " << form);
    const ScenarioRun run(observer_scenario(form));
    const std::optional<LoopPoles> poles = loop_poles(run);
    REQUIRE(poles);
    CHECK(poles->discrete);
    CHECK(poles->period_s == 0.1);
    check_placed_poles(poles->poles, 1e-9);
  }
  const FinishedRun shipped = run_scenario("observer_feedback.yaml");
  CHECK_THAT(run_stability(*shipped.run).verdict(),
             Catch::Equals("closed loop stable (largest |z| = 0.65)"));
}

TEST_CASE("an observer-based loop's gain closes on the poles it was designed for",
          "[scenarios][design][observer]") {
  // Broken at the plant input, L(z) = C_obs(z) P_zoh(z) with C_obs the observer and the
  // gain from y to -u. 1 + L = 0 is the closed loop: its roots must be the six placed
  // poles, as for the separation principle above.
  for (const std::string form : {"current", "predictive"}) {
    INFO("form " << form);
    const ScenarioRun run(observer_scenario(form));
    const std::optional<LoopGain> gain = loop_gain(run);
    REQUIRE(gain);
    CHECK(gain->form == "C_obs(z) P_zoh(z)");
    CHECK(gain->L.period_s == 0.1);
    Eigen::VectorXd characteristic = gain->L.den;
    REQUIRE(gain->L.num.size() <= characteristic.size());
    characteristic.tail(gain->L.num.size()) += gain->L.num;
    check_placed_poles(poly_roots(characteristic), 1e-7);
  }
}

TEST_CASE("an observer is refused with a computation delay, and names its keys",
          "[scenarios][design][observer]") {
  CHECK_THROWS_WITH(run_scenario("observer_feedback.yaml", {"controller.delay=0.01"}),
                    Catch::Contains("observer_feedback.yaml:") &&
                        Catch::Contains("controller.observer: needs delay 0"));
  CHECK_THROWS_WITH(run_scenario("observer_feedback.yaml", {"controller.observer.form=late"}),
                    Catch::Contains("controller.observer.form: unknown form 'late'"));
  CHECK_THROWS_WITH(run_scenario("observer_feedback.yaml", {"controller.observer.L=[1, 2]"}),
                    Catch::Contains("give exactly one of L, poles (z) and poles_s (s)"));
}

namespace {

// The antenna from its parameters over the observer's states [u_conv, theta, w]: the
// converter (tau 0.1 s), the motor (R 0.3, k 1.2, L 0: i = (u - k w) / R) and the rotor (J
// 20, b 240), a load torque on it (E); its ZOH model at T from this test's own expm.
struct AntennaModel {
  Eigen::Matrix3d A, Ad;
  Eigen::Vector3d B, E, Bd;
  Eigen::RowVector3d C;
};

AntennaModel antenna_model(double T) {
  const double J = 20.0, b = 240.0, R = 0.3, k = 1.2, tau_s = 0.1;
  AntennaModel m;
  m.A << -1.0 / tau_s, 0.0, 0.0, 0.0, 0.0, 1.0, k / (R * J), 0.0, -(b + k * k / R) / J;
  m.B << 1.0 / tau_s, 0.0, 0.0;
  m.E << 0.0, 0.0, -1.0 / J;
  m.C << 0.0, 1.0, 0.0;
  Eigen::Matrix4d augmented = Eigen::Matrix4d::Zero();
  augmented.topLeftCorner<3, 3>() = m.A * T;
  augmented.topRightCorner<3, 1>() = m.B * T;
  const Eigen::Matrix4d exact = augmented.exp();
  m.Ad = exact.topLeftCorner<3, 3>();
  m.Bd = exact.topRightCorner<3, 1>();
  return m;
}

// K, L and kr as the run designed them, over [u_conv, theta, w].
struct ObserverDesign {
  Eigen::RowVector3d K;
  Eigen::Vector3d L;
  double kr;
};

ObserverDesign observer_design(const nlohmann::json& design) {
  REQUIRE(design.at("states") == nlohmann::json::array({"converter.u", "rotor.theta", "rotor.w"}));
  const nlohmann::json &K = design.at("K"), &L = design.at("observer").at("L");
  return {Eigen::RowVector3d(K[0], K[1], K[2]), Eigen::Vector3d(L[0], L[1], L[2]), design.at("kr")};
}

}  // namespace

TEST_CASE("an observer-based loop rests at r and off it by a constant load",
          "[scenarios][design][observer]") {
  // The antenna at rest, with K, kr and L as the run designed them:
  //   A x + B u + E tau = 0,  u = -K x_hat + kr r,
  //   current:    x_hat = x_bar + L C (x - x_bar),  x_bar = Ad x_hat + Bd u
  //   predictive: x_hat = Ad x_hat + Bd u + L C (x - x_hat)
  // solved here for [x, the observer's state, u]. With no load kr's unit DC gain rests theta
  // at r; a load biases the estimate, and theta rests off r.
  const AntennaModel m = antenna_model(0.1);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (const std::string form : {"current", "predictive"}) {
    for (const double load_N_m : {0.0, 100.0}) {
      INFO("form " << form << ", load " << load_N_m << " N m");
      const FinishedRun r = run_scenario("observer_feedback.yaml",
                                         {"controller.observer.form=" + form,
                                          "disturbances={inputs: {tau_load: {type: step, value: " +
                                              number_text(load_N_m) + "}}}"});
      const nlohmann::json design = controller_report(*r.run);
      const auto [K, L, kr] = observer_design(design);
      const Eigen::Matrix3d &A = m.A, &Ad = m.Ad;
      const Eigen::Vector3d &B = m.B, &E = m.E, &Bd = m.Bd;
      const Eigen::RowVector3d& C = m.C;
      const double rho = 1.0;
      // Unknowns [x, x_o, u], x_o = x_bar (current) or x_hat (predictive).
      Eigen::Matrix<double, 7, 7> M = Eigen::Matrix<double, 7, 7>::Zero();
      Eigen::Matrix<double, 7, 1> rhs = Eigen::Matrix<double, 7, 1>::Zero();
      M.block<3, 3>(0, 0) = A;
      M.block<3, 1>(0, 6) = B;
      rhs.head<3>() = -E * load_N_m;
      // x_hat = H x_o + G x
      const Eigen::Matrix3d H = form == "current" ? Eigen::Matrix3d(I - L * C) : I;
      const Eigen::Matrix3d G =
          form == "current" ? Eigen::Matrix3d(L * C) : Eigen::Matrix3d::Zero();
      if (form == "current") {  // x_bar - Ad x_hat - Bd u = 0
        M.block<3, 3>(3, 3) = I - Ad * H;
        M.block<3, 3>(3, 0) = -Ad * G;
      } else {  // x_hat - Ad x_hat - Bd u - L C x + L C x_hat = 0
        M.block<3, 3>(3, 3) = I - Ad + L * C;
        M.block<3, 3>(3, 0) = -L * C;
      }
      M.block<3, 1>(3, 6) = -Bd;
      M.block<1, 3>(6, 3) = K * H;  // u + K x_hat = kr r
      M.block<1, 3>(6, 0) = K * G;
      M(6, 6) = 1.0;
      rhs(6) = kr * rho;
      const Eigen::Matrix<double, 7, 1> rest = M.fullPivLu().solve(rhs);
      const double theta = rest(1);
      if (load_N_m == 0.0) CHECK(theta == Approx(rho).epsilon(1e-12));

      const FinalValue end = final_value(*r.run, run_stability(*r.run));
      CHECK(end.exact);
      CHECK(end.value == Approx(theta).epsilon(1e-10));
      const OperatingPoint op = operating_point(*r.run);
      REQUIRE(op.state);
      REQUIRE(op.state_names.size() == 3);
      for (Eigen::Index i = 0; i < 3; ++i) {
        const auto name = design.at("states")[static_cast<std::size_t>(i)].get<std::string>();
        const auto at = std::find(op.state_names.begin(), op.state_names.end(), name);
        REQUIRE(at != op.state_names.end());
        CHECK((*op.state)[at - op.state_names.begin()] ==
              Approx(rest(i)).epsilon(1e-10).margin(1e-12));
      }
      CHECK(op.inputs[0].value == Approx(rest(6)).epsilon(1e-10).margin(1e-12));
      CHECK_THAT(op.inputs[0].source, Catch::Contains("(an observer's)"));
      // The run itself ends there: 5 s is 50 ticks of the slowest pole, 0.65.
      CHECK(r.trace.y.back() == Approx(theta).epsilon(1e-7));
    }
  }
}

TEST_CASE("an observer-based loop inside a cascade is lifted with its observer",
          "[scenarios][design][observer][multirate]") {
  // observer_feedback.yaml's loop at 0.1 s under a proportional outer loop at 0.5 s (Kp
  // 0.5) whose output is its reference. By separation, r moves x as full-state feedback
  // does, x+ = Phi x + Gamma r (Phi = Ad - Bd K, Gamma = Bd kr), and never the estimation
  // error (Ad - L C Ad, current form). Over the outer period r is held: Phi5 = Phi^5, Gamma5 =
  // sum Phi^i Gamma. Outer loop: L(z) = Kp C (zI - Phi5)^-1 Gamma5; lifted poles:
  // eig(Phi5 - Gamma5 Kp C) and the observer's 0.1^5, 0.15^5, 0.2^5. Inner loop, the outer
  // open: 1 + C_obs(z) P_zoh(z) vanishes at the six placed poles.
  const test::TempDir dir;
  std::string text = test::read_text(kScenarios + "observer_feedback.yaml");
  const std::size_t from = text.find("controller:\n"), to = text.find("setpoint:");
  REQUIRE(from < to);
  text.replace(from, to - from, R"(controllers:
  - {name: outer, type: pid, period: 0.5, Kp: 0.5, discretize: tustin}
  - name: inner
    type: state_feedback
    period: 0.1
    reference: outer
    command: v
    states: [rotor.theta, rotor.w, converter.u]
    poles: [0.35, 0.45, 0.65]
    kr: auto
    observer: {form: current, poles: [0.1, 0.15, 0.2]}
)");
  const ScenarioRun run(load_scenario(dir.write("observer_cascade.yaml", text)));
  const double kp = 0.5;
  const AntennaModel m = antenna_model(0.1);
  const ObserverDesign d = observer_design(run.controller_description().at("loops")[1]);
  const Eigen::Matrix3d Phi = m.Ad - m.Bd * d.K;
  Eigen::Matrix3d Phi5 = Eigen::Matrix3d::Identity();
  Eigen::Vector3d Gamma5 = Eigen::Vector3d::Zero();
  for (int i = 0; i < 5; ++i) {
    Gamma5 += Phi5 * m.Bd * d.kr;
    Phi5 = Phi * Phi5;
  }

  const MultirateLoopPoles lifted = multirate_loop_poles(run.linear_loop());
  REQUIRE(lifted.poles);
  std::vector<std::complex<double>> expected;
  const Eigen::VectorXcd loop = (Phi5 - kp * Gamma5 * m.C).eigenvalues();
  expected.assign(loop.begin(), loop.end());
  for (const double p : {0.1, 0.15, 0.2}) expected.emplace_back(std::pow(p, 5));
  REQUIRE(lifted.poles->poles.size() == expected.size());
  for (const std::complex<double>& p : expected) {
    INFO("pole " << p);
    CHECK(std::any_of(lifted.poles->poles.begin(), lifted.poles->poles.end(),
                      [&](std::complex<double> q) { return std::abs(q - p) < 1e-9; }));
  }

  const std::vector<CascadeLoopGain> gains = cascade_loop_gains(run.linear_loop());
  REQUIRE(gains.size() == 2);
  REQUIRE(gains[0].gain);
  test::check_loop_gain(gains[0].gain->L, test::BrokenLoop{Phi5, Gamma5}, m.C,
                        [&](std::complex<double>) { return kp; }, 0.5, {0.1, 1.0, 3.0, 6.0});
  REQUIRE(gains[1].gain);
  CHECK(gains[1].gain->form == "C_obs(z) P_zoh(z)");
  Eigen::VectorXd characteristic = gains[1].gain->L.den;
  characteristic.tail(gains[1].gain->L.num.size()) += gains[1].gain->L.num;
  check_placed_poles(poly_roots(characteristic), 1e-7);
}
