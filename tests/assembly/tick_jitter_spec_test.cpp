// controller.jitter as a scenario writes it: the distribution read, and every wrong value
// refused at its line and key.
#include "assembly/tick_jitter_spec.hpp"

#include <catch2/catch.hpp>

#include "assembly/yaml_document.hpp"
#include "cosim/core/error.hpp"

using namespace cosim;

namespace {

// jitter's mapping from `text` (one line of flow YAML), for a 1 ms period and `delay_s`.
TickJitter jitter(const std::string& text, double delay_s = 0.0) {
  ParameterMap root(parse_yaml_text("jitter: " + text + "\n", "p.yaml"), "p.yaml", "");
  return parse_tick_jitter(root.map("jitter"), 1e-3, delay_s);
}

}  // namespace

TEST_CASE("a jitter is read in seconds and kept in nanoseconds", "[jitter]") {
  const TickJitter uniform = jitter("{max: 2.0e-5, seed: 3}");
  CHECK(uniform.distribution == TickJitter::Distribution::uniform);
  CHECK(uniform.max_late == 20'000);
  CHECK(uniform.seed == 3);
  CHECK(describe(uniform) ==
        nlohmann::json{{"distribution", "uniform"}, {"max", 2.0e-5}, {"seed", 3}});
  const TickJitter normal =
      jitter("{distribution: normal, mean: 5.0e-6, std: 1.0e-6, max: 2.0e-5}");
  CHECK(normal.distribution == TickJitter::Distribution::normal);
  CHECK(normal.mean_ns == Approx(5'000.0).epsilon(1e-12));
  CHECK(normal.std_ns == Approx(1'000.0).epsilon(1e-12));
  CHECK(normal.seed == 0);
}

TEST_CASE("a wrong jitter is refused at its key", "[jitter]") {
  CHECK_THROWS_WITH(jitter("{max: 6.0e-4}", 5.0e-4),
                    Catch::Contains("p.yaml:1: jitter.max: the largest lateness 0.0006 s plus "
                                    "the delay 0.0005 s must stay below the period 0.001 s"));
  CHECK_THROWS_WITH(jitter("{distribution: poisson, max: 1.0e-5}"),
                    Catch::Contains("jitter.distribution: unknown distribution 'poisson'"));
  CHECK_THROWS_WITH(jitter("{mean: 1.0e-6, max: 1.0e-5}"),
                    Catch::Contains("jitter.mean: goes with distribution: normal"));
  CHECK_THROWS_WITH(jitter("{distribution: normal, mean: 1.0e-6, max: 1.0e-5}"),
                    Catch::Contains("jitter.std: missing"));
  CHECK_THROWS_WITH(jitter("{max: 1.0e-5, seed: -1}"),
                    Catch::Contains("jitter.seed: must be a whole number >= 0"));
  CHECK_THROWS_WITH(jitter("{max: 1.0e-5, seed: 2.5}"),
                    Catch::Contains("jitter.seed: must be a whole number >= 0"));
  CHECK_THROWS_WITH(jitter("{seed: 1}"), Catch::Contains("jitter.max: missing"));
  CHECK_THROWS_WITH(jitter("{max: 1.0e-5, spread: 1}"),
                    Catch::Contains("jitter.spread: unknown key"));
}
