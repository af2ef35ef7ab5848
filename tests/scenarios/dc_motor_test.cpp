// Seed case 3, the DC motor speed loop, against numbers from outside the engine: the
// seed references computed with scipy and Octave (tests/data/seed-references.json,
// key dc_motor), and, for the digital loop, the exact sampled-data recursion worked in
// this test: the plant's response over each log step by Eigen's matrix exponential, the
// controller by the Tustin substitution done by hand, the loop's poles by Eigen.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "app/scenario_run.hpp"
#include "app/summary.hpp"
#include "engine/error.hpp"
#include "engine/scenario.hpp"
#include "tests/app/temp_dir.hpp"

using namespace cosim;

namespace {

const std::string kScenarios = COSIM_SOURCE_DIR "/scenarios/dc_motor/";
constexpr double kStep_rad_s = 10.0;  // the scenarios' set-point

const nlohmann::json& reference() {
  static const nlohmann::json ref = [] {
    std::ifstream in(COSIM_TEST_DATA_DIR "/seed-references.json");
    return nlohmann::json::parse(in).at("dc_motor");
  }();
  return ref;
}

struct FinishedRun {
  std::unique_ptr<ScenarioRun> run;
  RunMetrics metrics;
  std::vector<SpecVerdict> verdicts;
};

FinishedRun run_scenario(const std::string& file, const std::vector<std::string>& overrides = {}) {
  FinishedRun r{std::make_unique<ScenarioRun>(load_scenario(kScenarios + file, overrides)), {}, {}};
  r.run->run();
  const MemoryLog& log = r.run->trace();
  r.metrics = compute_run_metrics(r.run->scenario(), log.t_s, log.r, log.y, log.u);
  r.verdicts = check_specs(r.run->scenario().specs, r.metrics);
  return r;
}

double metric(const FinishedRun& r, const std::string& label) {
  return metric_value(r.metrics, label);
}

bool all_pass(const std::vector<SpecVerdict>& verdicts) {
  return std::all_of(verdicts.begin(), verdicts.end(), [](const SpecVerdict& v) { return v.pass; });
}

// The plant x = [c, w], dx/dt = A x + B v, y = w, from the reference.
struct Plant2 {
  Eigen::Matrix2d A;
  Eigen::Vector2d B;
};

Plant2 reference_plant() {
  const auto& p = reference().at("plant");
  Plant2 plant;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) plant.A(i, j) = p.at("A").at(i).at(j).get<double>();
    plant.B(i) = p.at("B").at(i).get<double>();
  }
  return plant;
}

// x(t + h) = Phi x(t) + Gamma v for v held over h: expm([[A, B], [0, 0]] h).
struct Zoh {
  Eigen::Matrix2d Phi;
  Eigen::Vector2d Gamma;
};

Zoh zoh(const Plant2& p, double h_s) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M.topLeftCorner<2, 2>() = p.A * h_s;
  M.topRightCorner<2, 1>() = p.B * h_s;
  const Eigen::Matrix3d E = M.exp();
  return {E.topLeftCorner<2, 2>(), E.topRightCorner<2, 1>()};
}

// C(z) = (b0 z^2 + b1 z + b2) / (z^2 + a1 z + a2), descending powers.
struct Controller2 {
  std::vector<double> num, den;
};

// Tustin by hand: s = c (z - 1)/(z + 1), c = 2/T, in
// C(s) = (n0 s^2 + n1 s + n2) / (s^2 + d1 s + d2), times (z + 1)^2 / (z + 1)^2:
// n0 c^2 (z - 1)^2 + n1 c (z^2 - 1) + n2 (z + 1)^2 over the same with d, made monic.
Controller2 tustin_by_hand(double T_s) {
  const auto& cs = reference().at("controller_s");
  const double c = 2.0 / T_s;
  const auto substituted = [&](const nlohmann::json& p) {
    const double q0 = p.at(0).get<double>(), q1 = p.at(1).get<double>(), q2 = p.at(2).get<double>();
    return std::vector<double>{q0 * c * c + q1 * c + q2, -2.0 * q0 * c * c + 2.0 * q2,
                               q0 * c * c - q1 * c + q2};
  };
  Controller2 C{substituted(cs.at("num")), substituted(cs.at("den"))};
  const double lead = C.den[0];
  for (double& v : C.num) v /= lead;
  for (double& v : C.den) v /= lead;
  return C;
}

Controller2 reference_tustin_1e4() {
  const auto& t = reference().at("tustin_T1e-4");
  return {t.at("num").get<std::vector<double>>(), t.at("den").get<std::vector<double>>()};
}

std::vector<double> multiply(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> p(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) p[i + j] += a[i] * b[j];
  }
  return p;
}

// The loop's poles: the roots of den_C den_P + num_C num_P, with the ZOH plant
// P(z) = C (zI - Ad)^-1 Bd = (b2 z + a21 b1 - a11 b2) / (z^2 - tr(Ad) z + det(Ad)) for
// C = [0 1] (the adjugate of zI - Ad worked by hand), as the companion matrix's eigenvalues.
Eigen::VectorXcd loop_poles(const Plant2& plant, const Controller2& C, double T_s) {
  const Zoh d = zoh(plant, T_s);
  const Eigen::Matrix2d& Ad = d.Phi;
  const std::vector<double> num_p{d.Gamma(1), Ad(1, 0) * d.Gamma(0) - Ad(0, 0) * d.Gamma(1)};
  const std::vector<double> den_p{1.0, -Ad.trace(), Ad.determinant()};
  std::vector<double> chr = multiply(C.den, den_p);
  const std::vector<double> feedback = multiply(C.num, num_p);
  for (std::size_t i = 0; i < feedback.size(); ++i)
    chr[chr.size() - feedback.size() + i] += feedback[i];
  const Eigen::Index n = static_cast<Eigen::Index>(chr.size()) - 1;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    companion(0, j) = -chr[static_cast<std::size_t>(j) + 1] / chr[0];
  for (Eigen::Index i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  return companion.eigenvalues();
}

// The sampled loop worked exactly: at tick k, e = r - w, u(k) from the difference
// equation of C(z), held over the period; w at every log step h = T / substeps.
std::vector<double> exact_sampled_speed(const Plant2& plant, const Controller2& C, double T_s,
                                        int substeps, double duration_s) {
  const Zoh step = zoh(plant, T_s / substeps);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  std::vector<double> e_past(2, 0.0), u_past(2, 0.0), w{0.0};
  const auto ticks = static_cast<int>(std::lround(duration_s / T_s));
  for (int k = 0; k < ticks; ++k) {
    const double e = kStep_rad_s - x(1);
    const double u = C.num[0] * e + C.num[1] * e_past[0] + C.num[2] * e_past[1] -
                     C.den[1] * u_past[0] - C.den[2] * u_past[1];
    e_past = {e, e_past[0]};
    u_past = {u, u_past[0]};
    for (int i = 0; i < substeps; ++i) {
      x = step.Phi * x + step.Gamma * u;
      w.push_back(x(1));
    }
  }
  return w;
}

}  // namespace

TEST_CASE("dc motor analog baseline: step metrics of the continuous reference",
          "[scenarios][dc_motor]") {
  const FinishedRun r = run_scenario("analog_baseline.yaml");
  const auto& ref = reference().at("closed_loop_continuous").at("step_r10");
  const auto& m = ref.at("metrics");
  // The peak is the largest log point: 1e-5 s apart, near the peak y'' is about
  // -(5241 rad/s)^2 times the fast mode's amplitude (< 2 rad/s), so a sample misses the
  // peak by at most 0.5 |y''| (5e-6 s)^2 < 7e-4 rad/s.
  CHECK(r.metrics.step.peak == Approx(ref.at("peak_speed").get<double>()).margin(7e-4));
  CHECK(r.metrics.step.peak_time == Approx(m.at("peak_time").get<double>()).margin(1e-5));
  // Crossings are interpolated linearly over 1e-5 s where y' is hundreds of rad/s^2 and
  // y'' (1e3 rad/s)^2: the error is below 1e-7 s. 1e-6 s leaves room for the reference's
  // own grid and for y_final (at 50 ms) differing from 10 by the decayed mode (< 1e-3).
  CHECK(metric(r, "time_in_band(band=0.5)") ==
        Approx(ref.at("time_enter_and_stay_10pm0p5").get<double>()).margin(1e-6));
  CHECK(r.metrics.step.settling_time_5 ==
        Approx(m.at("settling_time_5pct").get<double>()).margin(1e-6));
  CHECK(r.metrics.step.rise_time == Approx(m.at("rise_time_10_90").get<double>()).margin(1e-6));
  // A log point: only CVODE's error (rtol 1e-9) separates it from the reference.
  const MemoryLog& log = r.run->trace();
  const auto at_10ms = std::find_if(log.t_s.begin(), log.t_s.end(),
                                    [](double t) { return std::abs(t - 0.01) < 1e-9; });
  REQUIRE(at_10ms != log.t_s.end());
  CHECK(log.y[static_cast<std::size_t>(at_10ms - log.t_s.begin())] ==
        Approx(ref.at("speed_at_10ms").get<double>()).margin(1e-6));
  // e1: in 10 +- 0.5 within 10 ms, peak below 12, zero steady-state error.
  CHECK(ref.at("spec_ok_10ms_and_12rads").get<bool>());
  CHECK(r.verdicts.size() == 4);
  CHECK(all_pass(r.verdicts));
  // The loop's poles in the s-plane, as the reference has them (the rotor angle's pole
  // at 0, outside the speed loop, does not change the largest magnitude).
  CHECK(r.run->loop_poles()->largest_magnitude() ==
        Approx(reference().at("closed_loop_continuous").at("poles").at("abs_max").get<double>())
            .epsilon(1e-9));
}

TEST_CASE("dc motor Tustin by hand matches the reference coefficients at 1e-4 s",
          "[scenarios][dc_motor]") {
  const Controller2 hand = tustin_by_hand(1e-4);
  const Controller2 ref = reference_tustin_1e4();
  for (std::size_t i = 0; i < 3; ++i) {
    // 1e-12 relative: the same rational arithmetic, rounded differently.
    CHECK(hand.num[i] == Approx(ref.num[i]).epsilon(1e-12));
    CHECK(hand.den[i] == Approx(ref.den[i]).epsilon(1e-12));
  }
}

TEST_CASE("dc motor digital Tustin: stability and specs at 1e-4 s and 1e-3 s from the poles",
          "[scenarios][dc_motor]") {
  const Plant2 plant = reference_plant();
  struct Case {
    double T_s;
    Controller2 C;
    bool stable;  // what the poles computed here say (checked below)
  };
  const std::vector<Case> cases{{1e-4, reference_tustin_1e4(), true},
                                {1e-3, tustin_by_hand(1e-3), false}};
  for (const Case& c : cases) {
    INFO("T = " << c.T_s << " s");
    const Eigen::VectorXcd poles = loop_poles(plant, c.C, c.T_s);
    CHECK((poles.cwiseAbs().maxCoeff() < 1.0) == c.stable);
    std::ostringstream period;
    period << "controller.period=" << c.T_s;
    const FinishedRun r = run_scenario("digital_tustin.yaml", {period.str()});
    const LoopPoles& loop = *r.run->loop_poles();
    CHECK(loop.discrete);
    // The engine's loop poles are the ones worked here (1e-9: two eigenvalue computations
    // of the same polynomial). The rotor's angle integrates w but reaches neither the
    // output nor the loop: the engine cancels that mode, as this 2-state model leaves it out.
    REQUIRE(loop.poles.size() == static_cast<std::size_t>(poles.size()));
    for (const std::complex<double>& p : poles) {
      INFO("pole " << p);
      CHECK(std::any_of(loop.poles.begin(), loop.poles.end(),
                        [&](const auto& q) { return std::abs(q - p) < 1e-9 * std::abs(p); }));
    }
    CHECK(loop.stable() == c.stable);

    // The trace at every log point against the exact sampled loop; 1e-6 of the largest
    // speed: CVODE's rtol 1e-9 and atol 1e-12 with a restart at every tick.
    const MemoryLog& log = r.run->trace();
    const double h_s = r.run->scenario().log_period_s;
    const int substeps = static_cast<int>(std::lround(c.T_s / h_s));
    const std::vector<double> w =
        exact_sampled_speed(plant, c.C, c.T_s, substeps, r.run->scenario().duration_s);
    REQUIRE(log.y.size() == w.size());
    double w_max = 0.0;
    for (const double v : w) w_max = std::max(w_max, std::abs(v));
    for (std::size_t i = 0; i < w.size(); i += 97)
      CHECK(log.y[i] == Approx(w[i]).margin(1e-6 * w_max));

    // e1 on the exact loop: in the band from 10 ms on, the peak below 12 rad/s, and at
    // the set-point at the end; the run's verdicts must say the same. `peak` is the
    // largest excursion in the step's direction (y_final - y0): on the diverging loop,
    // which ends below 0, that is its deepest swing, not its largest speed.
    bool in_band = true;
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (log.t_s[i] >= 0.01 - 1e-12 && std::abs(w[i] - kStep_rad_s) > 0.5) in_band = false;
    }
    const double direction = w.back() > w.front() ? 1.0 : -1.0;
    const double peak = *std::max_element(
        w.begin(), w.end(), [&](double a, double b) { return direction * a < direction * b; });
    const bool below_12 = peak <= 12.0;
    const bool at_setpoint = std::abs(w.back() - kStep_rad_s) <= 1e-3;
    CHECK(r.verdicts.at(0).pass == in_band);
    CHECK(r.verdicts.at(1).pass == below_12);
    CHECK(all_pass(r.verdicts) == (in_band && below_12 && at_setpoint));
  }
}

TEST_CASE("dc motor load torque: steady-state speed deviation |S Gtau| T at 1 Hz",
          "[scenarios][dc_motor]") {
  const FinishedRun r = run_scenario("load_disturbance.yaml");
  // 1e-4 relative: the 1 Hz peak sampled every 1 ms is within 5e-6 of its value, the
  // step's transient has decayed by t = 1 s (slowest pole -173 rad/s), CVODE's rtol 1e-9.
  CHECK(metric(r, "disturbance_peak(after=1)") ==
        Approx(reference().at("load_10mNm_1Hz").at("peak_dev_ss_at_1Hz").get<double>())
            .epsilon(1e-4));
  CHECK(all_pass(r.verdicts));  // e2: below 1 rad/s
}

TEST_CASE("dc motor sensor noise: the analog baseline's speed moves by |T| nu",
          "[scenarios][dc_motor]") {
  const FinishedRun r = run_scenario("sensor_noise.yaml");
  // 1e-3 rad/s: what is left of the step's slow mode (-173 rad/s) after 45 ms, about
  // 0.2 exp(-173 * 0.035) = 5e-4 rad/s, adds to the noise's effect; the log period 2e-6 s
  // samples the dominant 2e4 rad/s component within 6e-5 rad/s of its peak.
  CHECK(metric(r, "noise_peak(after=0.045)") ==
        Approx(reference().at("noise").at("peak_output_ss_periodic").get<double>()).margin(1e-3));
  CHECK(all_pass(r.verdicts));  // e3: below 1 rad/s
}

TEST_CASE("dc motor spec parameters: each metric takes its own, with file, line and key",
          "[scenarios][dc_motor][errors]") {
  const test::TempDir dir;
  std::ifstream in(kScenarios + "analog_baseline.yaml");
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const std::string spec = "{metric: time_in_band, band: 0.5, max: 0.01}";
  REQUIRE(text.find(spec) != std::string::npos);
  const auto with_spec = [&](const std::string& replacement) {
    std::string changed = text;
    changed.replace(changed.find(spec), spec.size(), replacement);
    return dir.write("spec.yaml", changed);
  };
  const auto error_of = [](const std::filesystem::path& file) {
    try {
      load_scenario(file);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  using Catch::Matchers::Contains;
  const std::string line = ":38: specs.0";  // the spec's line in analog_baseline.yaml
  CHECK_THAT(error_of(with_spec("{metric: time_in_band, max: 0.01}")),
             Contains(line + ".metric: time_in_band needs band"));
  CHECK_THAT(error_of(with_spec("{metric: time_in_band, band: -1, max: 0.01}")),
             Contains(line + ".band: must be > 0"));
  CHECK_THAT(error_of(with_spec("{metric: peak, band: 0.5, max: 12}")),
             Contains(line + ".band: band goes with metric time_in_band only"));
  CHECK_THAT(error_of(with_spec("{metric: noise_peak, max: 1}")),
             Contains(line + ".metric: noise_peak needs after"));
  CHECK_THAT(error_of(with_spec("{metric: disturbance_peak, after: 0.05, max: 1}")),
             Contains(line + ".after: must be below the duration"));
  CHECK_THAT(error_of(with_spec("{metric: peak, after: 0.01, max: 12}")),
             Contains(line + ".after: after goes with metrics disturbance_peak and noise_peak"));
}
