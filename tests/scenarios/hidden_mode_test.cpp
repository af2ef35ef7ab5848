// A growing plant mode that the loops can neither move nor see (tests/data/
// hidden_growing_mode.yaml, and with a second loop at its own rate
// hidden_growing_mode_two_loops.yaml): no loop pole shows it, so the verdict must come from
// the mode itself, and the run must bear it out. The numbers are closed forms: the mode at
// z = e^(0.5 T), and drift.x(t) = 1e-3 e^(0.5 t), which no loop touches.
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>

#include "cosim/analysis/loop_poles.hpp"
#include "cosim/analysis/stability.hpp"
#include "tests/scenarios/finished_run.hpp"

using namespace cosim;

namespace {

// The verdict names the one growing mode e^(0.5 T), the loops' own poles being stable, and
// the trace's drift.x is the closed form at every logged point.
void check_hidden_growth(const test::FinishedRun& r, double period_s, const char* mode_text) {
  const std::optional<LoopPoles> poles = loop_poles(*r.run);
  REQUIRE(poles);
  CHECK(poles->period_s == Approx(period_s).epsilon(1e-15));
  REQUIRE_FALSE(poles->poles.empty());
  for (const auto& p : poles->poles) CHECK(std::abs(p) < 1.0);
  REQUIRE(poles->growing_hidden.size() == 1);
  CHECK(poles->growing_hidden[0].real() == Approx(std::exp(0.5 * period_s)).epsilon(1e-12));
  CHECK(std::abs(poles->growing_hidden[0].imag()) < 1e-12);
  CHECK_FALSE(poles->stable());

  const Stability stability = run_stability(*r.run);
  CHECK_FALSE(stability.stable());
  CHECK_THAT(stability.verdict(), Catch::Contains("UNSTABLE") &&
                                      Catch::Contains("cannot move or cannot see") &&
                                      Catch::Contains(mode_text));

  const MemoryLog& log = r.trace;
  std::optional<std::size_t> x;
  for (std::size_t i = 0; i < log.state_names.size(); ++i) {
    if (log.state_names[i] == "drift.x") x = i;
  }
  REQUIRE(x);
  REQUIRE(log.t_s.size() > 50);
  for (std::size_t k = 0; k < log.t_s.size(); ++k) {
    INFO("t = " << log.t_s[k]);
    CHECK(log.states[*x][k] == Approx(1e-3 * std::exp(0.5 * log.t_s[k])).epsilon(1e-8));
  }
}

}  // namespace

TEST_CASE(
    "a growing mode the loop can neither move nor see makes the loop unstable and "
    "the run shows it",
    "[scenarios][stability]") {
  // The PI around 2 / (s + 2), its zero near the plant's pole: poles well inside the circle.
  const test::FinishedRun r = test::run_to_end(COSIM_TEST_DATA_DIR "/hidden_growing_mode.yaml");
  check_hidden_growth(r, 0.05, "z = 1.02532");
  CHECK(r.trace.y.back() == Approx(1.0).margin(1e-3));  // the loop 2 / (s + 2): e^(-8) left
}

TEST_CASE(
    "two loops at their own rates lifted over 0.1 s beside a growing mode neither "
    "can move or see",
    "[scenarios][stability]") {
  const test::FinishedRun r =
      test::run_to_end(COSIM_TEST_DATA_DIR "/hidden_growing_mode_two_loops.yaml");
  check_hidden_growth(r, 0.1, "z = 1.05127");
}
