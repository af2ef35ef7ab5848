// cosim analyze on the antenna scenarios: the reported models against the seed references
// (scipy/Octave, tests/data/seed-references.json), and the reported margins checked by
// evaluating the loop gain by hand from the printed coefficients at the printed crossover.
#include "app/analyze_command.hpp"
#include "app/commands.hpp"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>

#include "tests/seed_references.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using cosim::test::json_matrix;
using cosim::test::json_vector;
using cosim::test::relative_error;
using cosim::test::seed_references;
using nlohmann::json;

namespace {

const std::string kScenarios = COSIM_SOURCE_DIR "/scenarios/antenna/";

AnalyzeRequest request_for(const std::string& file, std::vector<std::string> overrides,
                           bool as_json) {
  AnalyzeRequest request;
  request.scenario_file = kScenarios + file;
  request.overrides = std::move(overrides);
  request.json = as_json;
  return request;
}

// exit_status: 0, or 1 for a loop the analysis finds unstable.
std::string analyze_text(const std::string& file, std::vector<std::string> overrides, bool as_json,
                         int exit_status = 0) {
  std::ostringstream out;
  CHECK(analyze_command(request_for(file, std::move(overrides), as_json), out) == exit_status);
  return out.str();
}

json analyze_json(const std::string& file, std::vector<std::string> overrides = {},
                  int exit_status = 0) {
  return json::parse(analyze_text(file, std::move(overrides), true, exit_status));
}

const json& antenna_seed() { return seed_references().at("antenna"); }

// The seed orders the antenna's states [theta, w, u]; the plant orders them its own way.
std::vector<Eigen::Index> seed_index_of_states(const json& plant) {
  const std::map<std::string, Eigen::Index> seed{
      {"rotor.theta", 0}, {"rotor.w", 1}, {"converter.u", 2}};
  std::vector<Eigen::Index> index;
  for (const auto& name : plant.at("states")) index.push_back(seed.at(name.get<std::string>()));
  return index;
}

// The seed's matrix with rows and/or columns put in the plant's state order.
Eigen::MatrixXd in_plant_order(const Eigen::MatrixXd& seed, const std::vector<Eigen::Index>& order,
                               bool rows, bool cols) {
  Eigen::MatrixXd m(seed.rows(), seed.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      m(i, j) = seed(rows ? order[static_cast<std::size_t>(i)] : i,
                     cols ? order[static_cast<std::size_t>(j)] : j);
    }
  }
  return m;
}

std::vector<double> sorted_real_parts(const json& roots) {
  std::vector<double> re = roots.at("re");
  std::sort(re.begin(), re.end());
  return re;
}

std::complex<double> polynomial_at(const json& coefficients, std::complex<double> x) {
  std::complex<double> value = 0.0;
  for (const auto& c : coefficients) value = value * x + c.get<double>();
  return value;
}

std::complex<double> tf_at(const json& tf, std::complex<double> x) {
  return polynomial_at(tf.at("num"), x) / polynomial_at(tf.at("den"), x);
}

// The reported margins against L evaluated by hand: |L| = 1 at the gain crossover with
// PM = 180 + arg L there, and arg L = 180 deg at the phase crossover with GM = -20 log10 |L|.
void check_margins(const json& loop_gain, const std::function<std::complex<double>(double)>& L) {
  const double to_deg = 180.0 / std::numbers::pi;
  REQUIRE_FALSE(loop_gain.at("phase_margin_deg").is_null());
  const std::complex<double> at_gc = L(loop_gain.at("gain_crossover_rad_s"));
  CHECK(std::abs(at_gc) == Approx(1.0).epsilon(1e-8));
  double pm = 180.0 + std::arg(at_gc) * to_deg;
  if (pm > 180.0) pm -= 360.0;
  CHECK(loop_gain.at("phase_margin_deg").get<double>() == Approx(pm).epsilon(1e-8));
  if (!loop_gain.at("gain_margin_db").is_null()) {
    const std::complex<double> at_pc = L(loop_gain.at("phase_crossover_rad_s"));
    CHECK(std::abs(at_pc.imag()) < 1e-8 * std::abs(at_pc));
    CHECK(at_pc.real() < 0.0);
    CHECK(loop_gain.at("gain_margin_db").get<double>() ==
          Approx(-20.0 * std::log10(std::abs(at_pc))).epsilon(1e-8));
  }
}

std::complex<double> on_unit_circle(double w_rad_s, double period_s) {
  return std::exp(std::complex<double>(0.0, w_rad_s * period_s));
}

// The rows of a bode CSV without bound columns: frequency_rad_s, magnitude_db, phase_deg.
std::vector<std::array<double, 3>> bode_rows(const std::filesystem::path& file) {
  std::ifstream csv(file);
  std::string line;
  std::getline(csv, line);
  CHECK(line == "frequency_rad_s,magnitude_db,phase_deg");
  std::vector<std::array<double, 3>> rows;
  for (char comma; std::getline(csv, line);) {
    std::istringstream fields(line);
    std::array<double, 3> row{};
    fields >> row[0] >> comma >> row[1] >> comma >> row[2];
    rows.push_back(row);
  }
  return rows;
}

// A bode row against L evaluated by hand at its frequency: 20 log10 |L| and arg L (mod 360).
void check_bode_row(const std::array<double, 3>& row, std::complex<double> L) {
  CHECK(row[1] == Approx(20.0 * std::log10(std::abs(L))).epsilon(1e-9));
  CHECK(std::remainder(row[2] - std::arg(L) * 180.0 / std::numbers::pi, 360.0) ==
        Approx(0.0).margin(1e-7));
}

}  // namespace

TEST_CASE("analyze: the antenna plant's continuous model is the seed's", "[analyze]") {
  const json plant = analyze_json("pole_placement.yaml").at("plant");
  const json& seed = antenna_seed().at("plant");
  const auto order = seed_index_of_states(plant);
  CHECK(relative_error(json_matrix(plant.at("A")),
                       in_plant_order(json_matrix(seed.at("A")), order, true, true)) < 1e-12);
  CHECK(relative_error(json_matrix(plant.at("B")),
                       in_plant_order(json_vector(seed.at("B")), order, true, false)) < 1e-12);
  CHECK(relative_error(json_matrix(plant.at("C")),
                       in_plant_order(json_vector(seed.at("C")).transpose(), order, false, true)) <
        1e-12);
  CHECK(json_matrix(plant.at("D"))(0, 0) == 0.0);
  CHECK(relative_error(json_vector(plant.at("transfer_function").at("num")),
                       json_vector(seed.at("tf_num"))) < 1e-9);
  CHECK(relative_error(json_vector(plant.at("transfer_function").at("den")),
                       json_vector(seed.at("tf_den"))) < 1e-9);
  CHECK(plant.at("dc_gain") == "infinite");  // the rotor integrates w
  CHECK(plant.at("input") == "v");
  CHECK(plant.at("output") == "rotor.theta");
}

TEST_CASE("analyze: pole placement on the ZOH model, against the seed", "[analyze]") {
  const json a = analyze_json("pole_placement.yaml");
  const json& seed_zoh = antenna_seed().at("zoh_T0.1");
  const auto order = seed_index_of_states(a.at("plant"));

  const json& zoh = a.at("zoh");
  CHECK(zoh.at("period") == 0.1);
  CHECK(relative_error(json_matrix(zoh.at("A")),
                       in_plant_order(json_matrix(seed_zoh.at("Ad")), order, true, true)) < 1e-9);
  CHECK(relative_error(json_matrix(zoh.at("B")),
                       in_plant_order(json_vector(seed_zoh.at("Bd")), order, true, false)) < 1e-9);
  const json& pz = zoh.at("transfer_function");
  CHECK(relative_error(json_vector(pz.at("num")), json_vector(seed_zoh.at("num"))) < 1e-6);
  CHECK(relative_error(json_vector(pz.at("den")), json_vector(seed_zoh.at("den"))) < 1e-9);
  const auto poles = sorted_real_parts(pz.at("poles"));
  const auto seed_poles = sorted_real_parts(seed_zoh.at("poles"));
  const auto zeros = sorted_real_parts(pz.at("zeros"));
  const auto seed_zeros = sorted_real_parts(seed_zoh.at("zeros"));
  REQUIRE(poles.size() == 3);
  REQUIRE(zeros.size() == 2);
  for (std::size_t i = 0; i < 3; ++i) CHECK(poles[i] == Approx(seed_poles[i]).margin(1e-9));
  for (std::size_t i = 0; i < 2; ++i) CHECK(zeros[i] == Approx(seed_zeros[i]).epsilon(1e-6));

  const json& seed_design = antenna_seed().at("pole_placement");
  const json& fb = a.at("controller").at("feedback_gain");
  const Eigen::RowVectorXd K = json_vector(fb.at("K")).transpose();
  const Eigen::MatrixXd seed_K =
      in_plant_order(json_vector(seed_design.at("K")).transpose(), order, false, true);
  for (Eigen::Index i = 0; i < 3; ++i) CHECK(K[i] == Approx(seed_K(0, i)).epsilon(1e-6));
  CHECK(a.at("controller").at("kr").get<double>() ==
        Approx(seed_design.at("kr").get<double>()).epsilon(1e-6));

  const json& loop = a.at("closed_loop");
  CHECK(loop.at("plane") == "z");
  CHECK(loop.at("stable") == true);
  const auto closed = sorted_real_parts(loop);
  REQUIRE(closed.size() == 3);
  CHECK(closed[0] == Approx(0.35).margin(1e-9));
  CHECK(closed[1] == Approx(0.45).margin(1e-9));
  CHECK(closed[2] == Approx(0.65).margin(1e-9));
  CHECK(loop.at("largest_magnitude").get<double>() == Approx(0.65).margin(1e-9));

  // Broken at the plant input: L(z) = K (zI - Ad)^-1 Bd, from the printed Ad, Bd and K.
  const json& gain = a.at("loop_gain");
  CHECK(gain.at("form") == "K (zI - Ad)^-1 Bd");
  const Eigen::MatrixXcd Ad = json_matrix(zoh.at("A")).cast<std::complex<double>>();
  const Eigen::VectorXcd Bd = json_matrix(zoh.at("B")).col(0).cast<std::complex<double>>();
  check_margins(gain, [&](double w) {
    const Eigen::MatrixXcd zI = on_unit_circle(w, 0.1) * Eigen::MatrixXcd::Identity(3, 3);
    const Eigen::VectorXcd x = (zI - Ad).partialPivLu().solve(Bd);
    return (K.cast<std::complex<double>>() * x)(0);
  });
}

TEST_CASE("analyze: the lead controller by Tustin, its C(z) and the loop's margins", "[analyze]") {
  const json a = analyze_json("lead_discretization.yaml");
  const json& cz = a.at("controller").at("transfer_function");
  const json& seed = antenna_seed().at("lead_discretizations_T0.1").at("Kc_2000").at("tustin");
  CHECK(cz.at("period") == 0.1);
  CHECK(relative_error(json_vector(cz.at("num")), json_vector(seed.at("num"))) < 1e-12);
  CHECK(relative_error(json_vector(cz.at("den")), json_vector(seed.at("den"))) < 1e-12);
  CHECK(a.at("closed_loop").at("stable") == true);

  // L(z) = C(z) P_zoh(z), each factor from its own printed coefficients.
  const json& gain = a.at("loop_gain");
  CHECK(gain.at("form") == "C(z) P_zoh(z)");
  const json& pz = a.at("zoh").at("transfer_function");
  check_margins(gain, [&](double w) {
    const std::complex<double> z = on_unit_circle(w, 0.1);
    return tf_at(cz, z) * tf_at(pz, z);
  });
  CHECK(gain.at("phase_margin_deg").get<double>() > 0.0);
}

TEST_CASE("analyze: the lead controller by forward Euler makes the loop unstable", "[analyze]") {
  const json a = analyze_json("lead_discretization.yaml",
                              {"controller.discretize.method=forward_euler"}, kExitSpecFailed);
  const json& cz = a.at("controller").at("transfer_function");
  const json& seed =
      antenna_seed().at("lead_discretizations_T0.1").at("Kc_2000").at("forward_euler");
  CHECK(relative_error(json_vector(cz.at("num")), json_vector(seed.at("num"))) < 1e-12);
  CHECK(relative_error(json_vector(cz.at("den")), json_vector(seed.at("den"))) < 1e-12);
  CHECK(a.at("closed_loop").at("stable") == false);
  CHECK(a.at("closed_loop").at("largest_magnitude").get<double>() > 1.0);
  CHECK_THAT(analyze_text("lead_discretization.yaml",
                          {"controller.discretize.method=forward_euler"}, false, kExitSpecFailed),
             Catch::Contains("closed loop UNSTABLE (pole -7.2"));
}

TEST_CASE("analyze: a growing mode the loop cannot move or see is listed and decides the verdict",
          "[analyze]") {
  // tests/data/hidden_growing_mode.yaml: beside the loop, x' = 0.5 x with nothing driving it.
  AnalyzeRequest request;
  request.scenario_file = COSIM_TEST_DATA_DIR "/hidden_growing_mode.yaml";
  std::ostringstream text;
  CHECK(analyze_command(request, text) == kExitSpecFailed);
  CHECK_THAT(text.str(), Catch::Contains("left out     s = 0.5 (grows") &&
                             Catch::Contains("cannot move or cannot see"));
  request.json = true;
  std::ostringstream as_json;
  CHECK(analyze_command(request, as_json) == kExitSpecFailed);
  const json a = json::parse(as_json.str());
  const json& growing = a.at("plant").at("growing_hidden_modes");
  REQUIRE(growing.size() == 1);
  CHECK(growing[0].at("re").get<double>() == Approx(0.5).epsilon(1e-12));
  CHECK(a.at("plant").at("hidden_modes").size() == 1);
  CHECK(a.at("closed_loop").at("stable") == false);
}

TEST_CASE("analyze: a pid's C(z) is its backward-Euler formula, and its loop gain is reported",
          "[analyze]") {
  // pid_limited.yaml: Kp 200, Ki 100, Kd 20, Tf 0.01 s, T 0.05 s, backward Euler s = (z-1)/(T z):
  // C(z) = Kp + Ki T z/(z - 1) + Kd (z - 1)/((Tf + T) z - Tf).
  const json a = analyze_json("pid_limited.yaml");
  const json& cz = a.at("controller").at("transfer_function");
  CHECK(cz.at("period") == 0.05);
  const double Kp = 200.0, Ki = 100.0, Kd = 20.0, Tf = 0.01, T = 0.05;
  for (const std::complex<double> z : {std::complex<double>(0.3, 0.7), {-0.5, 0.2}, {2.0, 0.0}}) {
    const std::complex<double> expected =
        Kp + Ki * T * z / (z - 1.0) + Kd * (z - 1.0) / ((Tf + T) * z - Tf);
    CHECK(std::abs(tf_at(cz, z) - expected) < 1e-9 * std::abs(expected));
  }
  const json& gain = a.at("loop_gain");
  CHECK(gain.at("form") == "C(z) P_zoh(z)");
  const json& pz = a.at("zoh").at("transfer_function");
  check_margins(gain, [&](double w) {
    const std::complex<double> z = on_unit_circle(w, T);
    return tf_at(cz, z) * tf_at(pz, z);
  });
}

TEST_CASE("analyze: the analog baseline is analysed on the plant alone, in s", "[analyze]") {
  const json a = analyze_json("lead_discretization.yaml", {"controller.discretize.method=none"});
  CHECK(a.at("plant").at("states").size() == 3);  // not the controller's state
  CHECK(a.at("zoh").is_null());
  CHECK(a.at("closed_loop").at("plane") == "s");
  CHECK(a.at("closed_loop").at("stable") == true);
  const json& cs = a.at("controller").at("transfer_function");
  CHECK(cs.at("period") == 0.0);
  const json& gain = a.at("loop_gain");
  CHECK(gain.at("form") == "C(s) P(s)");
  const json& ps = a.at("plant").at("transfer_function");
  check_margins(gain, [&](double w) {
    const std::complex<double> s(0.0, w);
    return tf_at(cs, s) * tf_at(ps, s);
  });
}

TEST_CASE("analyze: open loop reports the plant only", "[analyze]") {
  const json a = analyze_json("open_loop_step.yaml");
  CHECK(a.at("plant").at("states").size() == 3);
  CHECK(a.at("zoh").is_null());
  CHECK(a.at("controller").is_null());
  CHECK(a.at("closed_loop").is_null());
  CHECK(a.at("loop_gain").is_null());
}

TEST_CASE("analyze: the text report has every section", "[analyze]") {
  const std::string text = analyze_text("lead_discretization.yaml", {}, false);
  for (const char* section :
       {"plant ", "states ", "P(s) ", "DC gain ", "zoh model ", "P(z) ", "controller ", "C(s) ",
        "C(z) ", "closed loop ", "stable ", "loop gain ", "gain margin ", "phase margin "}) {
    INFO(section);
    CHECK(text.find(section) != std::string::npos);
  }
  CHECK(text.find("(600 z - 200) / (z + 0.6)") != std::string::npos);
}

TEST_CASE("analyze --bode writes the loop gain's bode.csv up to Nyquist", "[analyze]") {
  const cosim::test::TempDir dir;
  std::ostringstream out;
  AnalyzeRequest request = request_for("lead_discretization.yaml", {}, true);
  request.bode = true;
  request.out_dir = dir.path();
  REQUIRE(analyze_command(request, out) == 0);
  const json a = json::parse(out.str());
  const std::vector<std::array<double, 3>> rows = bode_rows(dir.path() / "bode.csv");
  REQUIRE(rows.size() == 501);  // five decades, 100 points each
  CHECK(rows.back()[0] == Approx(std::numbers::pi / 0.1).epsilon(1e-12));
  // A row against L = C(z) P_zoh(z) evaluated by hand from the printed coefficients.
  const std::complex<double> z = on_unit_circle(rows[400][0], 0.1);
  check_bode_row(rows[400], tf_at(a.at("controller").at("transfer_function"), z) *
                                tf_at(a.at("zoh").at("transfer_function"), z));
}

TEST_CASE("analyze --bode writes the specs' bounds as columns, nan where they do not reach",
          "[analyze]") {
  const cosim::test::TempDir dir;
  AnalyzeRequest request;
  request.scenario_file = COSIM_SOURCE_DIR "/scenarios/dc_motor/analog_baseline.yaml";
  request.bode = true;
  request.out_dir = dir.path();
  std::ostringstream out;
  REQUIRE(analyze_command(request, out) == 0);
  std::ifstream csv(dir.path() / "bode.csv");
  std::string line;
  std::getline(csv, line);
  CHECK(line == "frequency_rad_s,magnitude_db,phase_deg,min_bound_db,max_bound_db");
  // The first row lies below 2 pi rad/s, inside e2's range (30 dB) and outside e3's.
  std::getline(csv, line);
  CHECK_THAT(line, Catch::Matchers::EndsWith(",30,nan"));
}

TEST_CASE(
    "analyze on a cascade lists its controllers and the poles of the lifted loop, and no "
    "loop gain",
    "[app][analyze][cascade]") {
  const std::string text = analyze_text("../dc_motor/cascade.yaml", {}, false);
  CHECK_THAT(text, Catch::Contains("controllers  3, outer loops first") &&
                       Catch::Contains("position     pid, period 0.005 s, reference setpoint, "
                                       "feedback plant.output (the sensor)") &&
                       Catch::Contains("current      pid, period 5e-05 s, reference speed, "
                                       "feedback shunt, drives v") &&
                       Catch::Contains("0.005 s, the controllers' common period") &&
                       Catch::Contains("closed loop stable (largest |z| = 0.84217") &&
                       Catch::Contains("loop gain    none: several controllers"));
  // Two loops side by side, each on its own set-point: neither is outer.
  CHECK_THAT(analyze_text("../generic/two_zone_temperature.yaml", {}, false),
             Catch::Contains("controllers  2\n  heater2      pid, period 1 s, reference zone2"));
  const json a = analyze_json("../dc_motor/cascade.yaml");
  CHECK(a.at("closed_loop").at("period") == 0.005);
  CHECK(a.at("closed_loop").at("re").size() == 5);
  CHECK(a.at("loop_gain").is_null());
}

TEST_CASE("analyze on a cascade reports each loop's gain and margins, broken at its command",
          "[app][analyze][cascade]") {
  const std::string text = analyze_text("../dc_motor/cascade.yaml", {}, false);
  CHECK_THAT(text,
             Catch::Contains("loop gain    position: L(z) = C(z) P_inner(z) at T = 0.005 "
                             "s, negative feedback, broken at its command") &&
                 Catch::Contains("loop gain    speed: L(z) = C(z) P_inner(z) at T = 0.0005 s") &&
                 Catch::Contains("loop gain    current: L(z) = C(z) P_zoh(z) at T = 5e-05 s"));
  const json a = analyze_json("../dc_motor/cascade.yaml");
  const json& loops = a.at("loop_gains");
  REQUIRE(loops.size() == 3);
  const std::array<std::pair<const char*, double>, 3> named{
      {{"position", 0.005}, {"speed", 0.0005}, {"current", 5e-05}}};
  for (std::size_t i = 0; i < named.size(); ++i) {
    INFO(named[i].first);
    CHECK(loops[i].at("name") == named[i].first);
    CHECK(loops[i].at("period") == named[i].second);
    CHECK(loops[i].at("transfer_function").at("period") == named[i].second);
    CHECK(loops[i].at("phase_margin_deg").get<double>() > 0.0);
    CHECK(loops[i].at("gain_margin_db").get<double>() > 0.0);
    CHECK(loops[i].at("gain_crossover_rad_s").get<double>() > 0.0);
  }
  const json refused =
      analyze_json("../dc_motor/cascade.yaml", {"controllers.1.jitter={max: 1.0e-5}"});
  CHECK(refused.at("loop_gains").at(1).at("refusal") == "the controller 'speed' has tick jitter");
  CHECK(refused.at("loop_gains").at(2).contains("transfer_function"));
  // One controller: no loop_gains key, as before.
  CHECK(!analyze_json("lead_discretization.yaml").contains("loop_gains"));
}

TEST_CASE("analyze prints an observer's loop over two commands, its K given", "[app][analyze]") {
  // The design holds only the observer's (K is given): the controller line has no method.
  // The numbers are those tests/scenarios/two_zone_observer_test.cpp checks against the
  // recursion of plant and observer; K's rows and kr those of the scenario file.
  const std::string text = analyze_text("../generic/two_zone_observer.yaml", {}, false);
  CHECK_THAT(text,
             Catch::Contains("controller   state_feedback, period 0.5 s\n"
                             "  K q1         3.5 (rooms.T1), 0.5 (rooms.T2)\n"
                             "  K q2         0.5 (rooms.T1), 8.5 (rooms.T2)\n"
                             "  kr           [5, 10]\n"
                             "  observer     L = [0.545019, 4.59758], form = current, poles = "
                             "[0.606531, 0.67032]\n") &&
                 Catch::Contains("loop gain    q1: L(z) = C_obs(z) P_inner(z) at T = 0.5 s") &&
                 Catch::Contains("loop gain    q2: L(z) = C_obs(z) P_inner(z) at T = 0.5 s") &&
                 Catch::Contains("least sigma  0.117311 at 0.533678 rad/s"));
}

TEST_CASE("analyze --bode on a cascade writes each loop's bode_NAME.csv",
          "[app][analyze][cascade]") {
  const cosim::test::TempDir dir;
  { std::ofstream(dir.path() / "bode_elevation.csv") << "an earlier scenario's loop\n"; }
  std::ostringstream out;
  AnalyzeRequest request = request_for("../dc_motor/cascade.yaml", {}, true);
  request.bode = true;
  request.out_dir = dir.path();
  REQUIRE(analyze_command(request, out) == 0);
  const json a = json::parse(out.str());
  CHECK(!std::filesystem::exists(dir.path() / "bode.csv"));
  CHECK(!std::filesystem::exists(dir.path() / "bode_elevation.csv"));
  for (const json& loop : a.at("loop_gains")) {
    const std::string name = loop.at("name");
    INFO(name);
    const std::vector<std::array<double, 3>> rows =
        bode_rows(dir.path() / ("bode_" + name + ".csv"));
    // Five decades up to the loop's own Nyquist frequency; a row against its printed L(z).
    const double T = loop.at("period");
    REQUIRE(rows.size() == 501);
    CHECK(rows.back()[0] == Approx(std::numbers::pi / T).epsilon(1e-12));
    check_bode_row(rows[250], tf_at(loop.at("transfer_function"), on_unit_circle(rows[250][0], T)));
  }
  CHECK(a.at("loop_gains").size() == 3);
}
