// scenarios/generic/: plants given only as linear models, against numbers from outside
// the engine: the plant's exact response under the held commands, by Eigen's matrix
// exponential of its differential equation written here.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "tests/scenarios/finished_run.hpp"

using namespace cosim;

TEST_CASE("pid_second_order: 100/(s^2+4s+100) under a PID meets its specs, exactly sampled",
          "[scenarios][generic]") {
  const std::string file = COSIM_SOURCE_DIR "/scenarios/generic/pid_second_order.yaml";
  const test::FinishedRun as_shipped = test::run_to_end(file);
  REQUIRE(as_shipped.verdicts.size() == 5);
  for (const SpecVerdict& v : as_shipped.verdicts) {
    INFO(metric_label(v.spec) << " = " << v.value);
    CHECK(v.pass);
  }
  // Tight tolerances for the 1e-9 comparison.
  const test::FinishedRun r = test::run_to_end(file, {"solver.rtol=1e-12", "solver.atol=1e-14"});
  // y'' + 4 y' + 100 y = 100 u with x = [y, y'] and u held from each tick (the trace's u
  // at a tick is the new command): x(t) = exp([A B; 0 0] (t - t_k)) [x(t_k); u_k].
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M.topLeftCorner<2, 3>() << 0.0, 1.0, 0.0, -100.0, -4.0, 100.0;
  const MemoryLog& log = r.trace;
  const double period_s = 0.01;
  REQUIRE(log.t_s.size() > 300);
  double peak = 0.0;
  for (const double y : log.y) peak = std::max(peak, std::abs(y));
  Eigen::Vector3d at_tick(0.0, 0.0, log.u[0]);
  double t_tick = 0.0;
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    const double t = log.t_s[i];
    const Eigen::Vector3d x = Eigen::Matrix3d(M * (t - t_tick)).exp() * at_tick;
    INFO("t = " << t);
    CHECK(std::abs(log.y[i] - x(0)) <= 1e-9 * peak);
    if (std::abs(std::remainder(t, period_s)) < 1e-9) {  // a tick: the hold takes u_k
      at_tick = Eigen::Vector3d(x(0), x(1), log.u[i]);
      t_tick = t;
    }
  }
}
