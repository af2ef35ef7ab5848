// place and reference_gain against the eigenvalues they promise, the seed antenna design
// (scipy/Octave) and closed forms.
#include "cosim/lti/pole_placement.hpp"

#include <algorithm>

#include <catch2/catch.hpp>

#include "cosim/core/error.hpp"
#include "cosim/lti/discretize.hpp"
#include "tests/seed_references.hpp"

using cosim::Roots;
using cosim::StateSpace;
using cosim::test::json_vector;
using cosim::test::seed_references;

namespace {

StateSpace antenna_zoh() {
  const StateSpace plant{cosim::test::antenna_A(), cosim::test::antenna_B(),
                         cosim::test::antenna_C(), Eigen::MatrixXd::Zero(1, 1)};
  return cosim::c2d(plant, 0.1, cosim::DiscretizationMethod::zoh);
}

// Largest distance from a requested pole to the nearest eigenvalue of A - B K, relative to
// max(1, |pole|), each eigenvalue used once.
double placement_error(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                       const Eigen::RowVectorXd& K, Roots wanted) {
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * K).eigenvalues();
  Roots got(eig.begin(), eig.end());
  double worst = 0.0;
  for (const auto p : wanted) {
    auto nearest = std::min_element(
        got.begin(), got.end(), [&](auto a, auto b) { return std::abs(a - p) < std::abs(b - p); });
    worst = std::max(worst, std::abs(*nearest - p) / std::max(1.0, std::abs(p)));
    got.erase(nearest);
  }
  return worst;
}

}  // namespace

TEST_CASE("antenna at T = 0.1: K and kr of the seed design", "[lti][place][seed]") {
  const auto& ref = seed_references()["antenna"]["pole_placement"];
  const StateSpace d = antenna_zoh();
  const Roots poles{0.35, 0.45, 0.65};
  const Eigen::RowVectorXd expected = json_vector(ref["K"]).transpose();
  for (const auto& K : {cosim::place(d.A, d.B, poles), cosim::place_ackermann(d.A, d.B, poles)}) {
    // The issue asks for 1e-4 relative; both methods reach ~1e-12 against scipy's place.
    CHECK(cosim::test::relative_error(K, expected) < 1e-4);
    CHECK((K - expected).cwiseQuotient(expected).cwiseAbs().maxCoeff() < 1e-9);
    // The rounded values of the issue text: K = [171.6021, 15.1769, 0.1630].
    CHECK(K(0) == Approx(171.6021).epsilon(1e-6));
    CHECK(K(1) == Approx(15.1769).epsilon(1e-5));
    CHECK(K(2) == Approx(0.1630).epsilon(1e-3));
    CHECK(placement_error(d.A, d.B, K, poles) < 1e-12);
  }
  // Integrating plant with x1 = theta = y and w = u = 0 at rest: kr = K1 (seed convention).
  const Eigen::RowVectorXd K = cosim::place(d.A, d.B, poles);
  const double kr = cosim::reference_gain(d, K);
  CHECK(kr == Approx(ref["kr"].get<double>()).epsilon(1e-9));
  CHECK(kr == Approx(K(0)).epsilon(1e-9));
}

TEST_CASE("place: complex, repeated and larger pole sets", "[lti][place]") {
  const Eigen::MatrixXd A = cosim::test::antenna_A();
  const Eigen::MatrixXd B = cosim::test::antenna_B();
  // Continuous complex pair and a real pole.
  const Roots poles{{-4.0, 3.0}, {-4.0, -3.0}, -8.0};
  const Eigen::RowVectorXd K = cosim::place(A, B, poles);
  CHECK(placement_error(A, B, K, poles) < 1e-10);
  CHECK((K - cosim::place_ackermann(A, B, poles)).norm() < 1e-9 * K.norm());

  // Deadbeat (all poles at z = 0, a triple eigenvalue): eigenvalues of the defective
  // A - B K are only good to eps^(1/3), so check the defining property (A - B K)^3 = 0.
  const StateSpace d = antenna_zoh();
  const Eigen::RowVectorXd Kd = cosim::place(d.A, d.B, {0.0, 0.0, 0.0});
  const Eigen::MatrixXd closed = d.A - d.B * Kd;
  CHECK((closed * closed * closed).norm() < 1e-10 * std::pow(closed.norm(), 3.0));

  // Eight states: a chain of integrators with damping; poles spread over a decade.
  const Eigen::Index n = 8;
  Eigen::MatrixXd A8 = Eigen::MatrixXd::Zero(n, n);
  A8.diagonal(1).setOnes();
  A8.diagonal() = -Eigen::VectorXd::LinSpaced(n, 0.0, 0.7);
  const Eigen::VectorXd B8 = Eigen::VectorXd::Unit(n, n - 1);
  const Roots poles8{-1.0, -1.5, -2.0, -3.0, {-2.0, 1.0}, {-2.0, -1.0}, {-5.0, 4.0}, {-5.0, -4.0}};
  const Eigen::RowVectorXd K8 = cosim::place(A8, B8, poles8);
  // Conditioning of these eigenvalues (eigenvector matrix cond ~1e4) times eps: 1e-9 bound.
  CHECK(placement_error(A8, B8, K8, poles8) < 1e-9);
}

TEST_CASE("place refuses what it cannot do, and says why", "[lti][place]") {
  const Eigen::Matrix2d A = (Eigen::Matrix2d() << -1.0, 0.0, 0.0, -2.0).finished();
  const Eigen::Vector2d B(1.0, 0.0);
  CHECK_THROWS_WITH(
      cosim::place(A, B, {-3.0, -4.0}),
      Catch::Contains("(A, B) is not controllable (controllability matrix rank 1 < 2)"));
  CHECK_THROWS_WITH(cosim::place_ackermann(A, B, {-3.0, -4.0}),
                    Catch::Contains("not controllable"));
  const Eigen::Vector2d Bc(1.0, 1.0);
  CHECK_THROWS_WITH(cosim::place(A, Bc, {{-3.0, 1.0}, -4.0}),
                    Catch::Contains("no complex-conjugate partner"));
  CHECK_THROWS_WITH(cosim::place(A, Bc, {-3.0}), Catch::Contains("1 poles requested"));
  CHECK_THROWS_WITH(cosim::place(A, Eigen::Matrix2d::Identity(), {-3.0, -4.0}),
                    Catch::Contains("single-input"));
}

TEST_CASE("reference_gain: closed forms and the cases where it cannot exist", "[lti][place]") {
  // x' = -x + u, y = x, K = 1: closed loop x' = -2 x + kr r, DC gain kr/2, so kr = 2.
  const StateSpace first{Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Ones(1, 1),
                         Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1)};
  CHECK(cosim::reference_gain(first, Eigen::RowVectorXd::Ones(1)) == Approx(2.0).epsilon(1e-15));
  // Discrete x+ = 0.5 x + u, K = 0.3: x = 0.2 x + kr r at rest, x = kr r / 0.8, kr = 0.8.
  const StateSpace discrete{Eigen::MatrixXd::Constant(1, 1, 0.5), Eigen::MatrixXd::Ones(1, 1),
                            Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1), 0.1};
  CHECK(cosim::reference_gain(discrete, Eigen::RowVectorXd::Constant(1, 0.3)) ==
        Approx(0.8).epsilon(1e-15));
  // K = -1 leaves the closed loop x' = 0 x: pole at s = 0.
  CHECK_THROWS_WITH(cosim::reference_gain(first, Eigen::RowVectorXd::Constant(1, -1.0)),
                    Catch::Contains("pole at s = 0"));
  // Output that does not see the state: y = 0 * x, DC gain 0.
  StateSpace blind = first;
  blind.C.setZero();
  CHECK_THROWS_WITH(cosim::reference_gain(blind, Eigen::RowVectorXd::Ones(1)),
                    Catch::Contains("DC gain from r to y is 0, zero to within 1e-9"));
}

TEST_CASE("reference_gain: a DC gain below 1e-9 of its terms' size counts as zero",
          "[lti][place]") {
  // x1' = -x1 + u, x2' = -x2 + u, y = x1 - (1 - e) x2, K = 0: at rest x1 = x2 = r, so the
  // DC gain is e and its terms' size ||C|| ||x_r|| = sqrt(1 + (1 - e)^2) sqrt(2), about 2.
  // e = 1e-10 is below 1e-9 of it: kr = 1e10 would amplify what is nearly a zero at s = 0.
  const auto twin = [](double e) {
    Eigen::MatrixXd C(1, 2);
    C << 1.0, -(1.0 - e);
    return StateSpace{-Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Ones(2, 1), C,
                      Eigen::MatrixXd::Zero(1, 1)};
  };
  CHECK_THROWS_WITH(cosim::reference_gain(twin(1e-10), Eigen::RowVectorXd::Zero(2)),
                    Catch::Contains("DC gain from r to y is 1e-10, zero to within 1e-9 of its "
                                    "terms' size 2 (a zero at s = 0)"));
  // e = 1e-8 is 5e-9 of it, a real (small) gain: kr = 1 / e.
  CHECK(cosim::reference_gain(twin(1e-8), Eigen::RowVectorXd::Zero(2)) ==
        Approx(1e8).epsilon(1e-6));
}
