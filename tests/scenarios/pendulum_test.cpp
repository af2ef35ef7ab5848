// scenarios/pendulum/: the cart-pole written as an `ode`, against numbers from outside the
// engine: its small-angle model derived here by hand, discretized by Eigen's matrix
// exponential, closed with the controller's gains, has the requested poles; and the run
// ends balanced where the set-point put the cart.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "tests/scenarios/finished_run.hpp"

using namespace cosim;

TEST_CASE("swing_up_and_balance: the cart-pole recovers from 0.3 rad and meets its specs",
          "[scenarios][pendulum]") {
  const std::string file = COSIM_SOURCE_DIR "/scenarios/pendulum/swing_up_and_balance.yaml";
  const test::FinishedRun r = test::run_to_end(file);
  REQUIRE(r.verdicts.size() == 6);
  for (const SpecVerdict& v : r.verdicts) {
    INFO(metric_label(v.spec) << " = " << v.value);
    CHECK(v.pass);
  }
  const MemoryLog& log = r.trace;
  REQUIRE(log.state_names == std::vector<std::string>{"cart.x", "cart.v", "cart.th", "cart.w"});
  CHECK(log.states[2].front() == 0.3);
  CHECK(std::abs(log.states[2].back()) < 1e-4);        // upright, rad
  CHECK(std::abs(log.states[0].back() - 0.5) < 1e-3);  // at the set-point, m

  // The file's parameters, and its small-angle model upright with the cart's friction b:
  //   v' = (F - b v - m g th) / M,   w' = ((M + m) g th - F + b v) / (M l).
  const double M = 1.0, m = 0.1, l = 0.5, g = 9.81, b = 0.1, T = 0.01;
  Eigen::MatrixXd AB = Eigen::MatrixXd::Zero(5, 5);  // [A B; 0 0]
  AB.topRows(4) << 0, 1, 0, 0, 0,                    //
      0, -b / M, -m * g / M, 0, 1 / M,               //
      0, 0, 0, 1, 0,                                 //
      0, b / (M * l), (M + m) * g / (M * l), 0, -1 / (M * l);
  const Eigen::MatrixXd zoh = Eigen::MatrixXd(AB * T).exp();
  const Eigen::MatrixXd Ad = zoh.topLeftCorner(4, 4);
  const Eigen::VectorXd Bd = zoh.topRightCorner(4, 1);
  const nlohmann::json& c = r.run->controller_description();
  const std::vector<double> K = c.at("K").get<std::vector<double>>();
  REQUIRE(K.size() == 4);
  const Eigen::RowVector4d Kv(K[0], K[1], K[2], K[3]);
  const Eigen::VectorXcd closed = Eigen::MatrixXd(Ad - Bd * Kv).eigenvalues();
  for (const std::complex<double> s :
       {std::complex<double>(-2.0, 0.0), {-3.0, 0.0}, {-4.0, 2.0}, {-4.0, -2.0}}) {
    const std::complex<double> z = std::exp(s * T);
    double nearest = 1.0;
    for (Eigen::Index i = 0; i < closed.size(); ++i) {
      nearest = std::min(nearest, std::abs(closed[i] - z));
    }
    INFO("requested z = " << z);
    CHECK(nearest < 1e-6);
  }
}
