// c2d against the seed cases' numbers from scipy 1.10 / Octave 7.3 (tests/data).
#include <algorithm>

#include <catch2/catch.hpp>

#include "cosim/lti/discretize.hpp"
#include "tests/lti/lti_test_support.hpp"
#include "tests/seed_references.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

// scipy's expm and Eigen's are both Pade with scaling and squaring, ~1e-15 relative; the
// json's coefficients via ss2tf and tf paths differ from each other by ~1e-12 relative in
// the small numerator terms, so 1e-9 relative is the honest bound for coefficients.
constexpr double kReferenceMatrices = 1e-12;
constexpr double kReferenceCoefficients = 1e-9;

StateSpace antenna() {
  return StateSpace{cosim::test::antenna_A(), cosim::test::antenna_B(), cosim::test::antenna_C(),
                    Eigen::MatrixXd::Zero(1, 1)};
}

cosim::Roots json_roots(const nlohmann::json& j) {
  cosim::Roots r;
  for (std::size_t i = 0; i < j["re"].size(); ++i) r.emplace_back(j["re"][i], j["im"][i]);
  return r;
}

// Every expected root has an actual root within tol (sizes equal).
bool same_roots(const cosim::Roots& actual, const cosim::Roots& expected, double tol) {
  if (actual.size() != expected.size()) return false;
  return std::all_of(expected.begin(), expected.end(), [&](auto e) {
    return std::any_of(actual.begin(), actual.end(),
                       [&](auto a) { return std::abs(a - e) <= tol * std::max(1.0, std::abs(e)); });
  });
}

TransferFunction json_tf(const nlohmann::json& j, double T) {
  return cosim::make_transfer_function(json_vector(j["num"]), json_vector(j["den"]), T);
}

}  // namespace

TEST_CASE("antenna ZOH at T = 0.1 matches the seed Ad, Bd, P(z), poles and zeros", "[lti][seed]") {
  const auto& ref = seed_references()["antenna"]["zoh_T0.1"];
  const double T = ref["T"];
  const StateSpace d = cosim::c2d(antenna(), T, DiscretizationMethod::zoh);
  CHECK(cosim::test::relative_error(d.A, json_matrix(ref["Ad"])) < kReferenceMatrices);
  CHECK(cosim::test::relative_error(d.B, json_vector(ref["Bd"])) < kReferenceMatrices);

  const TransferFunction from_ss = cosim::to_transfer_function(d);
  CHECK(coefficient_error(from_ss.num, json_vector(ref["num_from_ss"])) < kReferenceCoefficients);
  CHECK(coefficient_error(from_ss.den, json_vector(ref["den_from_ss"])) < kReferenceCoefficients);
  const auto& plant = seed_references()["antenna"]["plant"];
  const TransferFunction from_tf = cosim::c2d(
      cosim::make_transfer_function(json_vector(plant["tf_num"]), json_vector(plant["tf_den"])), T,
      DiscretizationMethod::zoh);
  CHECK(coefficient_error(from_tf.num, json_vector(ref["num"])) < kReferenceCoefficients);
  CHECK(coefficient_error(from_tf.den, json_vector(ref["den"])) < kReferenceCoefficients);

  // Roots of cubic/quadratic with distinct roots: ~1e-14; zeros from the numerator: 1e-9.
  CHECK(same_roots(cosim::poles(d), json_roots(ref["poles"]), 1e-12));
  CHECK(same_roots(cosim::zeros(from_ss), json_roots(ref["zeros"]), 1e-9));
}

TEST_CASE("lead C(s) = Kc (s+10)/(s+80) at T = 0.1: Euler and Tustin seed coefficients",
          "[lti][seed]") {
  // Which gain convention do the json's "Kc_2000" entries use? Worked by hand with T = 0.1:
  //  Tustin s = 20 (z-1)/(z+1): Kc (30 z - 10)/(100 z + 60) = Kc (0.3 z - 0.1)/(z + 0.6).
  //  The json has num [600, -200], den [1, 0.6], so Kc = 600/0.3 = 2000: C(s) =
  //  2000 (s+10)/(s+80), Kc multiplying the monic factors (DC gain 2000*10/80 = 250).
  //  Forward Euler s = 10 (z-1): Kc 10 z/(10 z + 70) = 2000 z/(z + 7)  -> json [2000, 0]/[1, 7].
  //  Backward Euler s = 10 (z-1)/z: Kc (20 z - 10)/(90 z - 10) = (4000/9 z - 2000/9)/(z - 1/9)
  //  -> json [444.44, -222.22]/[1, -0.1111]. All three agree with the Kc-times-monic reading.
  const auto& ref = seed_references()["antenna"]["lead_discretizations_T0.1"]["Kc_2000"];
  const TransferFunction lead = cosim::test::tf({2000.0, 20000.0}, {1.0, 80.0});
  const double T = 0.1;
  for (const auto& [name, method] :
       {std::pair{"forward_euler", DiscretizationMethod::forward_euler},
        std::pair{"backward_euler", DiscretizationMethod::backward_euler},
        std::pair{"tustin", DiscretizationMethod::tustin}}) {
    INFO(name);
    const TransferFunction expected = json_tf(ref[name], T);
    const TransferFunction actual = cosim::c2d(lead, T, method);
    // Exact substitutions of short decimals: rounding only.
    CHECK(coefficient_error(actual.num, expected.num) < 1e-13);
    CHECK(coefficient_error(actual.den, expected.den) < 1e-13);
    // The json's stability flag: pole magnitude < 1.
    const bool stable = std::abs(cosim::poles(actual)[0]) < 1.0;
    CHECK(stable == ref[name]["stable"].get<bool>());
  }
}

TEST_CASE("DC motor speed controller, Tustin at T = 1e-4, matches the seed", "[lti][seed]") {
  const auto& dc = seed_references()["dc_motor"];
  const TransferFunction controller = cosim::make_transfer_function(
      json_vector(dc["controller_s"]["num"]), json_vector(dc["controller_s"]["den"]));
  const TransferFunction d = cosim::c2d(controller, 1e-4, DiscretizationMethod::tustin);
  const TransferFunction expected = json_tf(dc["tustin_T1e-4"], 1e-4);
  // Substitution in double precision on coefficients up to 1.4e6: ~1e-15 relative each.
  CHECK(coefficient_error(d.num, expected.num) < 1e-12);
  CHECK(coefficient_error(d.den, expected.den) < 1e-12);
  CHECK(same_roots(cosim::zeros(controller), json_roots(dc["controller_s"]["zeros"]), 1e-12));
  CHECK(same_roots(cosim::poles(controller), json_roots(dc["controller_s"]["poles"]), 1e-12));
}
