// Seed case 3, the DC motor speed loop, against numbers from outside the engine: the
// seed references computed with scipy and Octave (tests/data/seed-references.json,
// key dc_motor), and, for the digital loop, the exact sampled-data recursion worked in
// this test: the plant's response over each log step by Eigen's matrix exponential, the
// controller by the Tustin substitution done by hand, the loop's poles by Eigen.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "cosim/analysis/loop_analysis.hpp"
#include "cosim/analysis/loop_bode.hpp"
#include "cosim/analysis/loop_gain.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/analysis/operating_point.hpp"
#include "cosim/analysis/run_metrics.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/seed_references.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;

namespace {

const std::string kScenarios = COSIM_SOURCE_DIR "/scenarios/dc_motor/";
constexpr double kStep_rad_s = 10.0;  // the scenarios' set-point

const nlohmann::json& reference() { return test::seed_references().at("dc_motor"); }

using test::FinishedRun;

FinishedRun run_scenario(const std::string& file, const std::vector<std::string>& overrides = {}) {
  return test::run_to_end(kScenarios + file, overrides);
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

struct Polynomials {
  std::vector<double> num, den;  // descending powers
};

// The plant sampled at T with a computation delay tau: the command u(k) reaches the hold at
// kT + tau, so x(k+1) = Phi x(k) + B0 u(k) + B1 u(k-1) with B0 the ZOH input over T - tau and
// B1 = Phi(T - tau) times the ZOH input over tau. For C = [0 1], with row w of the adjugate
// of zI - Phi worked by hand, [Phi21, z - Phi11]:
//   P(z) = (Phi21 (B0_c z + B1_c) + (z - Phi11)(B0_w z + B1_w)) / (z det(zI - Phi)),
// and without a delay (B1 = 0, the z cancels) the ZOH model
//   P(z) = (B0_w z + Phi21 B0_c - Phi11 B0_w) / det(zI - Phi).
Polynomials sampled_plant_by_hand(const Plant2& plant, double T_s, double tau_s = 0.0) {
  const Eigen::Matrix2d Phi = zoh(plant, T_s).Phi;
  const Zoh late = zoh(plant, T_s - tau_s);
  const Eigen::Vector2d B0 = late.Gamma;
  const std::vector<double> det{1.0, -Phi.trace(), Phi.determinant()};
  if (tau_s == 0.0) return {{B0(1), Phi(1, 0) * B0(0) - Phi(0, 0) * B0(1)}, det};
  const Eigen::Vector2d B1 = late.Phi * zoh(plant, tau_s).Gamma;
  return {
      {B0(1), Phi(1, 0) * B0(0) + B1(1) - Phi(0, 0) * B0(1), Phi(1, 0) * B1(0) - Phi(0, 0) * B1(1)},
      multiply(det, {1.0, 0.0})};
}

std::complex<double> polyval(const std::vector<double>& p, std::complex<double> x) {
  std::complex<double> v = 0.0;
  for (const double c : p) v = v * x + c;
  return v;
}

// The loop's poles: the roots of den_C den_P + num_C num_P with the sampled plant above, as
// the companion matrix's eigenvalues.
Eigen::VectorXcd loop_poles(const Plant2& plant, const Controller2& C, double T_s,
                            double tau_s = 0.0) {
  const Polynomials p = sampled_plant_by_hand(plant, T_s, tau_s);
  std::vector<double> chr = multiply(C.den, p.den);
  const std::vector<double> feedback = multiply(C.num, p.num);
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
  const MemoryLog& log = r.trace;
  const auto at_10ms = std::find_if(log.t_s.begin(), log.t_s.end(),
                                    [](double t) { return std::abs(t - 0.01) < 1e-9; });
  REQUIRE(at_10ms != log.t_s.end());
  CHECK(log.y[static_cast<std::size_t>(at_10ms - log.t_s.begin())] ==
        Approx(ref.at("speed_at_10ms").get<double>()).margin(1e-6));
  // e1: in 10 +- 0.5 within 10 ms, peak below 12, zero steady-state error.
  CHECK(ref.at("spec_ok_10ms_and_12rads").get<bool>());
  CHECK(r.verdicts.size() == 7);  // and the frequency-domain specs (tested below)
  CHECK(all_pass(r.verdicts));
  // The loop's poles in the s-plane, as the reference has them (the rotor angle's pole
  // at 0, outside the speed loop, does not change the largest magnitude).
  CHECK(loop_poles(*r.run)->largest_magnitude() ==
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
    const LoopPoles loop = *loop_poles(*r.run);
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
    const MemoryLog& log = r.trace;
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
    // largest excursion towards the set-point (r_final - y0 > 0): on the diverging loop,
    // which ends below 0, its largest speed, not its far swing.
    bool in_band = true;
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (log.t_s[i] >= 0.01 - 1e-12 && std::abs(w[i] - kStep_rad_s) > 0.5) in_band = false;
    }
    const double peak = *std::max_element(w.begin(), w.end());
    const bool below_12 = peak <= 12.0;
    const bool at_setpoint = std::abs(w.back() - kStep_rad_s) <= 1e-3;
    CHECK(r.verdicts.at(0).pass == in_band);
    CHECK(r.verdicts.at(1).pass == below_12);
    const std::vector<SpecVerdict> time_domain(r.verdicts.begin(), r.verdicts.begin() + 4);
    CHECK(all_pass(time_domain) == (in_band && below_12 && at_setpoint));
  }
}

TEST_CASE("dc motor computation delay: the sampled model, the loop poles and the margins",
          "[scenarios][dc_motor][delay]") {
  // digital_tustin.yaml at T = 1e-4 s with the command reaching the hold 90 us after the
  // sample: the loop's poles and phase margin worked by hand (sampled_plant_by_hand), and
  // the analysis's sampled model run in closed loop against the integrated trace.
  const double T = 1e-4, tau = 9e-5;
  const Plant2 plant = reference_plant();
  const Controller2 C = reference_tustin_1e4();
  const FinishedRun r = run_scenario("digital_tustin.yaml", {"controller.delay=9e-05"});

  // The poles: the rotor angle's mode is left out (not seen), the held command adds one.
  const Eigen::VectorXcd poles = loop_poles(plant, C, T, tau);
  const LoopPoles loop = *loop_poles(*r.run);
  REQUIRE(loop.poles.size() == static_cast<std::size_t>(poles.size()));
  REQUIRE(poles.size() == 5);
  for (const std::complex<double>& p : poles) {
    INFO("pole " << p);
    // 1e-8: two eigenvalue computations of a quintic's roots.
    CHECK(std::any_of(loop.poles.begin(), loop.poles.end(),
                      [&](const auto& q) { return std::abs(q - p) < 1e-8 * std::abs(p); }));
  }
  CHECK(loop.largest_magnitude() == Approx(poles.cwiseAbs().maxCoeff()).epsilon(1e-8));
  CHECK(loop.stable() == (poles.cwiseAbs().maxCoeff() < 1.0));
  // The delay moves the loop: its largest pole is not the delay-free one.
  const double undelayed = loop_poles(plant, C, T).cwiseAbs().maxCoeff();
  CHECK(std::abs(loop.largest_magnitude() - undelayed) > 1e-5);  // 4e-4 here, noise 1e-8

  // The phase margin where |L| = 1, worked from L = C(z) P(z) by hand at the crossover.
  const Polynomials P = sampled_plant_by_hand(plant, T, tau);
  const auto L_by_hand = [&](double w) {
    const std::complex<double> z = std::polar(1.0, w * T);
    return polyval(C.num, z) / polyval(C.den, z) * polyval(P.num, z) / polyval(P.den, z);
  };
  const LoopAnalysis a = analyze_loop(*r.run);
  REQUIRE(a.loop_gain);
  const StabilityMargins& m = a.loop_gain->margins;
  REQUIRE(m.gain_crossover_rad_s);
  REQUIRE(m.phase_margin_deg);
  const double wc = *m.gain_crossover_rad_s;
  CHECK(std::abs(L_by_hand(wc)) == Approx(1.0).epsilon(1e-8));
  CHECK(*m.phase_margin_deg ==
        Approx(std::remainder(180.0 + std::arg(L_by_hand(wc)) * 180.0 / std::numbers::pi, 360.0))
            .margin(1e-6));
  // The spec reads the same margin, and with it the run's verdict.
  REQUIRE(a.specs.size() == 3);
  CHECK(a.specs[2].value.value == *m.phase_margin_deg);
  CHECK(r.verdicts.at(6).value == Approx(*m.phase_margin_deg).epsilon(1e-12));

  // The analysis's sampled model (4 states: i, w, theta and the held v(k-1)) in closed loop
  // with C's difference equation gives the trace at every tick: CVODE's rtol 1e-9.
  REQUIRE(a.zoh);
  const StateSpace& d = *a.zoh;
  CHECK(a.zoh_states.back() == "v(k-1)");
  REQUIRE(d.states() == 4);
  const MemoryLog& log = r.trace;
  const auto substeps = static_cast<std::size_t>(std::lround(T / r.run->scenario().log_period_s));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(d.states());
  std::vector<double> e_past(2, 0.0), u_past(2, 0.0);
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k * substeps < log.y.size(); ++k) {
    const double y = (d.C * x)(0);
    worst = std::max(worst, std::abs(y - log.y[k * substeps]));
    scale = std::max(scale, std::abs(y));
    const double e = kStep_rad_s - y;
    const double u = C.num[0] * e + C.num[1] * e_past[0] + C.num[2] * e_past[1] -
                     C.den[1] * u_past[0] - C.den[2] * u_past[1];
    e_past = {e, e_past[0]};
    u_past = {u, u_past[0]};
    x = d.A * x + d.B * u;
  }
  INFO("largest |w| " << scale << " rad/s, largest difference " << worst);
  CHECK(worst <= 1e-6 * scale);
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
  const std::pair<const char*, const char*> cases[] = {
      {"{metric: time_in_band, max: 0.01}", ".metric: time_in_band needs band"},
      {"{metric: time_in_band, band: -1, max: 0.01}", ".band: must be > 0"},
      {"{metric: peak, band: 0.5, max: 12}", ".band: band goes with metric time_in_band only"},
      {"{metric: noise_peak, max: 1}", ".metric: noise_peak needs after"},
      {"{metric: disturbance_peak, after: 0.05, max: 1}", ".after: must be below the duration"},
      {"{metric: peak, after: 0.01, max: 12}",
       ".after: after goes with metrics disturbance_peak and noise_peak"},
  };
  for (const auto& [spec_text, reason] : cases) {
    CHECK_THAT(error_of(with_spec(spec_text)), Contains(line + reason));
  }
}

namespace {

// The seed's parameters, as the scenarios give them.
constexpr double kR_ohm = 10.0, kL_H = 8.0e-3, kK = 0.05, kJ = 3.5e-7, kB = 1.0e-4;

Eigen::Index index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) FAIL("no '" << name << "' in " << joined(names));
  return it - names.begin();
}

const InputChannel& channel(const OperatingPoint& op, const std::string& input) {
  for (const InputChannel& c : op.channels) {
    if (c.input == input) return c;
  }
  FAIL("no channel from '" << input << "'");
  return op.channels.front();
}

// |L(jw)| in dB from the seed's polynomials: C(s) = num_C / den_C and Gv = num / den_monic.
double loop_gain_db_by_hand(double w_rad_s) {
  const auto polyval = [](const nlohmann::json& p, std::complex<double> s) {
    std::complex<double> v = 0.0;
    for (const auto& c : p) v = v * s + c.get<double>();
    return v;
  };
  const std::complex<double> s(0.0, w_rad_s);
  const auto& cs = reference().at("controller_s");
  const auto& p = reference().at("plant");
  const std::complex<double> L = polyval(cs.at("num"), s) / polyval(cs.at("den"), s) *
                                 polyval(p.at("Gv_num_monic"), s) /
                                 polyval(p.at("Gv_den_monic"), s);
  return 20.0 * std::log10(std::abs(L));
}

// L(exp(j w T)) = C(z) P_zoh(z), P_zoh(z) = [0 1] (zI - Phi)^-1 Gamma, worked here.
std::complex<double> digital_loop_gain(const Zoh& d, const Controller2& C, double T_s,
                                       double w_rad_s) {
  const std::complex<double> z = std::polar(1.0, w_rad_s * T_s);
  const auto poly = [&](const std::vector<double>& q) { return (q[0] * z + q[1]) * z + q[2]; };
  const Eigen::Matrix2cd zI_A =
      z * Eigen::Matrix2cd::Identity() - d.Phi.cast<std::complex<double>>();
  const std::complex<double> P = (zI_A.inverse() * d.Gamma.cast<std::complex<double>>())(1);
  return poly(C.num) / poly(C.den) * P;
}

}  // namespace

TEST_CASE("dc motor analyze: equilibrium, both inputs' models, Gv and Gtau against the seed",
          "[scenarios][dc_motor][analyze]") {
  // A mean load torque of 2 mN m under the 1 Hz sine, which averages out over the run.
  const double tau_N_m = 2.0e-3;
  const ScenarioRun run(load_scenario(kScenarios + "load_disturbance.yaml",
                                      {"disturbances.inputs.tau_load.offset=0.002"}));
  const OperatingPoint op = operating_point(run);
  // The controller holds w at the set-point: the seed's equilibrium
  // w = (k v - R tau) / (k^2 + b R) solved for v, then c = (b v + k tau) / (k^2 + b R).
  const double den = kK * kK + kB * kR_ohm;
  const double v = (kStep_rad_s * den + kR_ohm * tau_N_m) / kK;
  const double c = (kB * v + kK * tau_N_m) / den;
  REQUIRE(op.inputs.size() == 2);
  CHECK(op.inputs[0].name == "v");
  CHECK(op.inputs[0].value == Approx(v).epsilon(1e-12));
  CHECK(op.inputs[1].name == "tau_load");
  CHECK(op.inputs[1].value == Approx(tau_N_m).epsilon(1e-9));
  REQUIRE(op.state_names.size() == 2);  // the rotor angle has no rest value: it drifts at w
  const Eigen::Index ic = index_of(op.state_names, "motor.i"),
                     iw = index_of(op.state_names, "rotor.w");
  REQUIRE(op.state);
  CHECK((*op.state)[ic] == Approx(c).epsilon(1e-12));
  CHECK((*op.state)[iw] == Approx(kStep_rad_s).epsilon(1e-12));
  REQUIRE(op.drifting.size() == 1);
  CHECK(op.drifting[0].name == "rotor.theta");
  CHECK(op.drifting[0].rate_per_s == Approx(kStep_rad_s).epsilon(1e-12));

  // The model over [c, w] and both inputs: A, B and the load column E from the reference.
  const auto& p = reference().at("plant");
  const std::array<Eigen::Index, 2> at{ic, iw};
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      CHECK(op.model.A(at[i], at[j]) == Approx(p.at("A")[i][j].get<double>()).epsilon(1e-12));
    }
    CHECK(op.model.B(at[i], 0) == Approx(p.at("B")[i].get<double>()).margin(1e-9));
    CHECK(op.model.B(at[i], 1) == Approx(p.at("E_load")[i].get<double>()).margin(1e-6));
  }

  // Gv = 1.786e7 / (s^2 + 1536 s + 1.25e6) as the reference's monic form; Gtau =
  // -(L s + R) / (L J) over the same denominator, worked from the parameters.
  const InputChannel& gv = channel(op, "v");
  const InputChannel& gt = channel(op, "tau_load");
  for (const InputChannel* g : {&gv, &gt}) {
    const Eigen::VectorXd& tf_den = g->G.den;
    REQUIRE(tf_den.size() == 3);
    for (Eigen::Index i = 0; i < 3; ++i) {
      CHECK(tf_den[i] == Approx(p.at("Gv_den_monic")[i].get<double>()).epsilon(1e-9));
    }
    // The poles -767.86 +- 812.65j: omega_n = |p| (the reference's abs_max, the seed's
    // 1.12e3 rad/s) and the damping -Re(p)/|p| = 0.6868 (the seed prints 0.67).
    const double re = p.at("poles").at("re")[0], wn = p.at("poles").at("abs_max");
    REQUIRE(g->poles.size() == 2);
    for (const PoleDamping& m : g->poles) {
      CHECK(m.pole.real() == Approx(re).epsilon(1e-9));
      CHECK(std::abs(m.pole.imag()) ==
            Approx(std::abs(p.at("poles").at("im")[0].get<double>())).epsilon(1e-9));
      CHECK(m.natural_frequency_rad_s == Approx(wn).epsilon(1e-9));
      CHECK(m.damping == Approx(-re / wn).epsilon(1e-9));
    }
  }
  REQUIRE(gv.G.num.size() == 1);
  CHECK(gv.G.num[0] == Approx(p.at("Gv_num_monic")[0].get<double>()).epsilon(1e-9));
  REQUIRE(gt.G.num.size() == 2);
  CHECK(gt.G.num[0] == Approx(-1.0 / kJ).epsilon(1e-9));
  CHECK(gt.G.num[1] == Approx(-kR_ohm / (kL_H * kJ)).epsilon(1e-9));
  // Static gains k / (k^2 + b R) and -R / (k^2 + b R): the seed's 2857.1 (69.1 dB).
  CHECK(gv.static_gain == Approx(kK / den).epsilon(1e-9));
  CHECK(gt.static_gain == Approx(-kR_ohm / den).epsilon(1e-9));
  CHECK(gt.static_gain == Approx(-2857.1).margin(0.05));
  CHECK(20.0 * std::log10(std::abs(gt.static_gain)) == Approx(69.12).margin(0.005));
}

TEST_CASE("dc motor analyze: a proportional speed loop rests off the set-point by the load",
          "[scenarios][dc_motor][analyze]") {
  // v = Kp (r - w) with no integral action: at rest R i + k w = v and k i = b w + tau give
  // w = (Kp k r - R tau) / (Kp k + k^2 + b R), worked from the parameters. Analog (C(0) =
  // Kp) and through Tustin (C(1) = Kp), with a constant 2 mN m load under the sine.
  const double kp = 0.5, tau_N_m = 2.0e-3;
  const double w = (kp * kK * kStep_rad_s - kR_ohm * tau_N_m) / (kp * kK + kK * kK + kB * kR_ohm);
  const double v = kp * (kStep_rad_s - w), c = (kB * w + tau_N_m) / kK;
  for (const std::string discretize : {"none", "tustin"}) {
    const ScenarioRun run(
        load_scenario(kScenarios + "load_disturbance.yaml",
                      {"disturbances.inputs.tau_load.offset=0.002", "controller.num=[0.5]",
                       "controller.den=[1.0]", "controller.discretize=" + discretize}));
    const OperatingPoint op = operating_point(run);
    INFO(discretize);
    REQUIRE(op.state);
    CHECK((*op.state)[index_of(op.state_names, "rotor.w")] == Approx(w).epsilon(1e-12));
    CHECK((*op.state)[index_of(op.state_names, "motor.i")] == Approx(c).epsilon(1e-12));
    CHECK(op.inputs[0].value == Approx(v).epsilon(1e-12));
    CHECK(op.inputs[1].value == Approx(tau_N_m).epsilon(1e-12));
    CHECK_THAT(op.inputs[0].source,
               Catch::Matchers::Contains(discretize == "none" ? "C(0) = 0.5" : "C(1) = 0.5"));
  }
}

TEST_CASE("dc motor analyze: an open-loop plant with an integrator has no equilibrium",
          "[scenarios][dc_motor][analyze]") {
  // Output theta, no controller: the angle now feeds the output, so it cannot be set aside
  // as drifting, and A x + B u = 0 has no unique solution. (With a controller holding
  // theta at r there is one: w = 0, c = 0, v = 0.)
  const ScenarioRun open(
      load_scenario(kScenarios + "impulse_response.yaml", {"plant.output=rotor.theta"}));
  const OperatingPoint op = operating_point(open);
  CHECK(!op.state);
  REQUIRE(op.notes.size() == 1);
  CHECK_THAT(op.notes[0], Catch::Matchers::Contains("singular"));
  const ScenarioRun held(
      load_scenario(kScenarios + "analog_baseline.yaml", {"plant.output=rotor.theta"}));
  const OperatingPoint hp = operating_point(held);
  REQUIRE(hp.state_names.size() == 3);
  REQUIRE(hp.state);
  CHECK((*hp.state)[index_of(hp.state_names, "rotor.theta")] == Approx(kStep_rad_s).epsilon(1e-12));
  CHECK(hp.inputs[0].value == Approx(0.0).margin(1e-12));
}

TEST_CASE("dc motor frequency specs: |L| bounds and the phase margin, analog and digital",
          "[scenarios][dc_motor][analyze]") {
  // The analog loop against |L(jw)| worked from the seed's polynomials: the least |L|
  // below 2 pi rad/s and the greatest above 2e4 rad/s sit at the range's ends (|L| falls
  // monotonically there), the phase margin is the reference's.
  const ScenarioRun analog(load_scenario(kScenarios + "analog_baseline.yaml"));
  const std::vector<FrequencySpecResult> specs = analyze_loop(analog).specs;
  REQUIRE(specs.size() == 3);
  CHECK(metric_label(specs[0].spec) == "loop_gain_min(below=6.283185307179586)");
  CHECK(specs[0].value.value == Approx(loop_gain_db_by_hand(2.0 * std::numbers::pi)).margin(1e-9));
  REQUIRE(specs[0].value.at_rad_s);
  CHECK(*specs[0].value.at_rad_s == Approx(2.0 * std::numbers::pi).epsilon(1e-12));
  CHECK(specs[1].value.value == Approx(loop_gain_db_by_hand(2.0e4)).margin(1e-9));
  REQUIRE(specs[1].value.at_rad_s);
  CHECK(*specs[1].value.at_rad_s == Approx(2.0e4).epsilon(1e-12));
  const auto& margins = reference().at("closed_loop_continuous").at("margins");
  CHECK(specs[2].value.value == Approx(margins.at("phase_margin_deg").get<double>()).margin(1e-6));
  REQUIRE(specs[2].value.at_rad_s);
  CHECK(*specs[2].value.at_rad_s ==
        Approx(margins.at("gain_crossover_w").get<double>()).epsilon(1e-6));
  for (const FrequencySpecResult& s : specs) CHECK(s.pass);
  // A finer scan by hand finds nothing worse inside the ranges.
  for (double w = 1e-3; w <= 2.0 * std::numbers::pi; w *= 1.001)
    CHECK(loop_gain_db_by_hand(w) >= specs[0].value.value - 1e-9);
  for (double w = 2.0e4; w <= 1e9; w *= 1.001)
    CHECK(loop_gain_db_by_hand(w) <= specs[1].value.value + 1e-9);

  // The same verdicts in the run's summary, as the time-domain ones are.
  const FinishedRun r = run_scenario("analog_baseline.yaml");
  REQUIRE(r.verdicts.size() == 7);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(r.verdicts[4 + i].value == Approx(specs[i].value.value).epsilon(1e-12));
  }
  CHECK(all_pass(r.verdicts));

  // The digital loop at 1e-4 s: L(z) = C(z) P_zoh(z) from the reference's Tustin C(z) and
  // the plant sampled here by expm, evaluated on the unit circle up to pi/T only.
  const double T = 1e-4;
  const Zoh d = zoh(reference_plant(), T);
  const Controller2 C = reference_tustin_1e4();
  const auto L_by_hand = [&](double w) { return digital_loop_gain(d, C, T, w); };
  const ScenarioRun digital(load_scenario(kScenarios + "digital_tustin.yaml"));
  const std::vector<FrequencySpecResult> dspecs = analyze_loop(digital).specs;
  REQUIRE(dspecs.size() == 3);
  const double nyquist = std::numbers::pi / T;
  CHECK(dspecs[0].value.value ==
        Approx(20.0 * std::log10(std::abs(L_by_hand(2.0 * std::numbers::pi)))).margin(1e-6));
  CHECK(dspecs[0].pass);
  CHECK_THAT(dspecs[1].value.note,
             Catch::Matchers::Contains("up to the Nyquist frequency 31415.9"));
  double worst_db = -1e300;
  for (double w = 2.0e4; w <= nyquist; w *= 1.0001)
    worst_db = std::max(worst_db, 20.0 * std::log10(std::abs(L_by_hand(w))));
  worst_db = std::max(worst_db, 20.0 * std::log10(std::abs(L_by_hand(nyquist))));
  CHECK(dspecs[1].value.value == Approx(worst_db).margin(1e-3));
  CHECK(dspecs[1].pass == (worst_db <= -20.0));
  // The phase margin where |L| = 1, worked from L by hand at the reported crossover.
  REQUIRE(dspecs[2].value.at_rad_s);
  const double wc = *dspecs[2].value.at_rad_s;
  CHECK(std::abs(L_by_hand(wc)) == Approx(1.0).epsilon(1e-8));
  const double pm = 180.0 + std::arg(L_by_hand(wc)) * 180.0 / std::numbers::pi;
  CHECK(dspecs[2].value.value == Approx(std::remainder(pm, 360.0)).margin(1e-6));
  CHECK(dspecs[2].pass == (dspecs[2].value.value >= 45.0));
}

namespace {

// The trace's speed against C exp(A t) x0+ at every log point, x0+ the state just after
// t = 0 (the initial state plus any impulse's jump), to 1e-6 of the largest |w|: CVODE's
// rtol 1e-10 over a smooth decay, restarted at the jump.
void check_against_closed_form(const FinishedRun& r, const Eigen::Vector2d& x0) {
  const Plant2 plant = reference_plant();
  const MemoryLog& log = r.trace;
  REQUIRE(log.t_s.size() > 100);
  std::vector<double> w;
  for (const double t : log.t_s) w.push_back((Eigen::Matrix2d(plant.A * t).exp() * x0)(1));
  double scale = 0.0;
  for (const double v : w) scale = std::max(scale, std::abs(v));
  double worst = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) worst = std::max(worst, std::abs(log.y[i] - w[i]));
  INFO("largest |w| " << scale << ", largest error " << worst);
  CHECK(worst <= 1e-6 * scale);
}

}  // namespace

TEST_CASE("dc motor impulse responses of Gv and Gtau: the state jumps by B area",
          "[scenarios][dc_motor][impulse]") {
  const Plant2 plant = reference_plant();
  const auto& p = reference().at("plant");
  SECTION("1 V s on v: x(0+) = B") {
    const FinishedRun r = run_scenario("impulse_response.yaml");
    check_against_closed_form(r, plant.B);
    const MemoryLog& log = r.trace;
    const auto c = std::find(log.state_names.begin(), log.state_names.end(), "motor.i");
    REQUIRE(c != log.state_names.end());
    CHECK(log.states[static_cast<std::size_t>(c - log.state_names.begin())].front() ==
          Approx(p.at("B")[0].get<double>()).epsilon(1e-12));
  }
  SECTION("1 mN m s on the load torque: x(0+) = E 1e-3") {
    const FinishedRun r = run_scenario(
        "impulse_response.yaml", {"setpoint.area=0", "disturbances.inputs.tau_load.area=1.0e-3"});
    const Eigen::Vector2d E(p.at("E_load")[0].get<double>(), p.at("E_load")[1].get<double>());
    check_against_closed_form(r, 1e-3 * E);
  }
  SECTION("an impulse later in the run jumps the state there") {
    const FinishedRun r = run_scenario("impulse_response.yaml", {"setpoint.time=0.005"});
    const MemoryLog& log = r.trace;
    for (std::size_t i = 0; i < log.t_s.size(); ++i) {
      const double t = log.t_s[i];
      const double w =
          t < 0.005 - 1e-12 ? 0.0 : (Eigen::Matrix2d(plant.A * (t - 0.005)).exp() * plant.B)(1);
      CHECK(log.y[i] == Approx(w).margin(1e-6 * 7000.0));
    }
  }
}

TEST_CASE("dc motor free response from an initial state: exp(A t) x0",
          "[scenarios][dc_motor][impulse]") {
  const FinishedRun r = run_scenario("free_response.yaml");
  check_against_closed_form(r, Eigen::Vector2d(0.1, 10.0));
}

TEST_CASE("an impulse is refused where the Dirac would reach an output",
          "[scenarios][dc_motor][impulse][errors]") {
  // With L = 0 the current is algebraic: torque = k (v - k w) / R carries v directly.
  ScenarioRun run(
      load_scenario(kScenarios + "impulse_response.yaml", {"plant.components.motor.L=0"}));
  try {
    run.run();
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("an impulse on plant input 'v'") &&
                             Catch::Matchers::Contains("feedthrough"));
  }
}

TEST_CASE("dc motor seeded Gaussian noise: repeatable, and the speed moves by |T| std",
          "[scenarios][dc_motor][noise]") {
  const std::string file = "sensor_noise_gaussian.yaml";
  const FinishedRun a = run_scenario(file), b = run_scenario(file);
  const FinishedRun other = run_scenario(file, {"disturbances.sensor_noise.seed=7"});
  CHECK(a.trace.y == b.trace.y);
  CHECK(a.trace.y_meas == b.trace.y_meas);
  CHECK(a.trace.y != other.trace.y);

  // White noise of variance std^2 at the ticks reaches the speed at the ticks through
  // -T(z), T = L / (1 + L): var = std^2 (1/pi) int_0^pi |T(exp(j theta))|^2 dtheta
  // (Parseval), integrated here by the midpoint rule on L worked by hand.
  const double T = 1e-4, std_rad_s = 0.5, after_s = 0.05;
  const Zoh d = zoh(reference_plant(), T);
  const Controller2 C = reference_tustin_1e4();
  constexpr int kSteps = 200000;
  double mean_T2 = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const double theta = (i + 0.5) * std::numbers::pi / kSteps;
    const std::complex<double> L = digital_loop_gain(d, C, T, theta / T);
    mean_T2 += std::norm(L / (1.0 + L)) / kSteps;
  }
  const double predicted = std_rad_s * std::sqrt(mean_T2);
  const MemoryLog& log = a.trace;
  double sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    if (log.t_s[i] < after_s) continue;
    sum2 += (log.y[i] - kStep_rad_s) * (log.y[i] - kStep_rad_s);
    ++n;
  }
  const double measured = std::sqrt(sum2 / n);
  INFO("predicted std " << predicted << " rad/s, measured " << measured << " over " << n);
  // 2000 correlated samples: the estimate's spread is a few percent; 15% is generous.
  CHECK(measured == Approx(predicted).epsilon(0.15));
  // The largest deviation of ~2000 draws lies a few standard deviations out.
  const double peak = metric(a, "noise_peak(after=0.05)");
  CHECK(peak > 2.0 * predicted);
  CHECK(peak < 6.0 * predicted);
}

TEST_CASE("dc motor sensor anti-aliasing filter: a first-order low-pass state of the plant",
          "[scenarios][dc_motor][sensor]") {
  // The free response measured through 1 / (s / wc + 1): the filter state f obeys
  // f' = wc (w - f), so [c, w, f] evolves by exp(A3 t) with A3 = [[A, 0], [wc e_w, -wc]].
  const double cutoff_hz = 200.0, wc = 2.0 * std::numbers::pi * cutoff_hz;
  const test::TempDir dir;
  std::ifstream in(kScenarios + "free_response.yaml");
  const std::string text(std::istreambuf_iterator<char>(in), {});
  ScenarioRun run(load_scenario(
      dir.write("filtered.yaml", text + "sensor: {anti_aliasing: {cutoff_hz: 200.0}}\n")));
  MemoryLog log;
  run.run({&log});
  Eigen::Matrix3d A3 = Eigen::Matrix3d::Zero();
  A3.topLeftCorner<2, 2>() = reference_plant().A;
  A3(2, 1) = wc;
  A3(2, 2) = -wc;
  const Eigen::Vector3d x0(0.1, 10.0, 0.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    const Eigen::Vector3d x = Eigen::Matrix3d(A3 * log.t_s[i]).exp() * x0;
    worst = std::max({worst, std::abs(log.y_meas[i] - x(2)), std::abs(log.y[i] - x(1))});
  }
  CHECK(worst <= 1e-6 * 10.0);       // of the initial speed
  CHECK(log.y_meas.front() == 0.0);  // the filter starts at rest, the speed at 10
  // A bad cutoff is an error at its key.
  try {
    load_scenario(dir.write("bad.yaml", text + "sensor: {anti_aliasing: {cutoff_hz: -1}}\n"));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("sensor.anti_aliasing.cutoff_hz: must be > 0"));
  }
}

TEST_CASE("dc motor sensor noise per frequency: each sine reaches the speed by |T(jw)|",
          "[scenarios][dc_motor][noise]") {
  // Once the step has settled, y - r = -T nu: at each of the three noise frequencies a
  // sine of amplitude |T(jw)| times the noise's. The amplitudes come from a least-squares
  // fit of sin and cos at the three frequencies (and a constant for what is left of the
  // step) over the steady window; |T| from the reference.
  const FinishedRun r = run_scenario("sensor_noise.yaml");
  const auto& noise = reference().at("noise");
  const MemoryLog& log = r.trace;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    if (log.t_s[i] >= 0.045) rows.push_back(i);
  }
  const auto n = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd M(n, 7);
  Eigen::VectorXd e(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = log.t_s[rows[static_cast<std::size_t>(k)]];
    for (int f = 0; f < 3; ++f) {
      const double w = noise.at("w")[f].get<double>();
      M(k, 2 * f) = std::sin(w * t);
      M(k, 2 * f + 1) = std::cos(w * t);
    }
    M(k, 6) = 1.0;
    e(k) = log.y[rows[static_cast<std::size_t>(k)]] - kStep_rad_s;
  }
  const Eigen::VectorXd c = M.colPivHouseholderQr().solve(e);
  for (int f = 0; f < 3; ++f) {
    const double amplitude = std::hypot(c(2 * f), c(2 * f + 1));
    const double predicted =
        noise.at("amplitudes")[f].get<double>() * noise.at("abs_T_at_w")[f].get<double>();
    INFO("w = " << noise.at("w")[f] << " rad/s: " << amplitude << " vs " << predicted);
    // 1e-3 relative, and 1e-5 rad/s for the smallest (9e-3 rad/s at 1e5 rad/s): the slow
    // mode's remainder (< 5e-4 rad/s, decaying) is not quite the constant of the fit.
    CHECK(amplitude == Approx(predicted).epsilon(1e-3).margin(1e-5));
  }
}

TEST_CASE("dc motor Bode data: the loop gain with the specs' bounds on |L| beside it",
          "[scenarios][dc_motor][analyze]") {
  const ScenarioRun run(load_scenario(kScenarios + "analog_baseline.yaml"));
  const LoopBode bode = loop_bode(loop_gain(run)->L, run.scenario().specs);
  const std::size_t rows = bode.frequency_rad_s.size();
  REQUIRE(bode.min_bound_db.size() == rows);
  REQUIRE(bode.max_bound_db.size() == rows);
  int below = 0, above = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const double w = bode.frequency_rad_s[i];
    // e2: 30 dB up to 2 pi rad/s; e3: -20 dB from 2e4 rad/s on; NaN outside.
    if (w <= 2.0 * std::numbers::pi) {
      CHECK(bode.min_bound_db[i] == 30.0);
    } else {
      CHECK(std::isnan(bode.min_bound_db[i]));
    }
    if (w >= 2.0e4) {
      CHECK(bode.max_bound_db[i] == -20.0);
    } else {
      CHECK(std::isnan(bode.max_bound_db[i]));
    }
    CHECK(bode.magnitude_db[i] == Approx(loop_gain_db_by_hand(w)).margin(1e-6));
    below += w <= 2.0 * std::numbers::pi;
    above += w >= 2.0e4;
  }
  CHECK(below > 10);
  CHECK(above > 10);
  CHECK(rows > static_cast<std::size_t>(below + above));
  // The grid reaches a decade below the bound's end at 2 pi rad/s: 0.1 rad/s, so the
  // bound shows over its range and not only near the crossover.
  CHECK(bode.frequency_rad_s.front() <= 0.1 * (1.0 + 1e-9));
}
