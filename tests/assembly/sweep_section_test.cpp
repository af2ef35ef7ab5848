// A scenario's sweep: section (assembly/sweep_section) and the runs it makes
// (assembly/sweep_plan): ranges expanded to the values a hand computation gives, errors
// with file, line and key, run k's place in the grid and its draws independent of the
// number of runs, and each distribution's draws inside its support with its median.
#include <catch2/catch.hpp>
#include <cmath>

#include "assembly/yaml_document.hpp"
#include "cosim/assembly/sweep_plan.hpp"
#include "cosim/assembly/sweep_section.hpp"
#include "cosim/core/error.hpp"

using namespace cosim;

namespace {

SweepSpec parse_sweep(const std::string& text) {
  ParameterMap m(parse_yaml_text(text, "s.yaml"), "s.yaml", "");
  return parse_sweep_section(m.map("sweep"));
}

const SweptValue& value_of(const SweepRunPlan& run, const std::string& key) {
  for (const SweptValue& v : run.values) {
    if (v.key == key) return v;
  }
  FAIL("no key " << key);
  return run.values.front();
}

double drawn(const SweepRunPlan& run, const std::string& key) {
  return std::stod(value_of(run, key).text);
}

}  // namespace

TEST_CASE("a grid takes value lists and ranges, linear or logarithmic", "[sweep]") {
  const SweepSpec s = parse_sweep(
      "sweep:\n"
      "  grid:\n"
      "    controller.discretize: [tustin, zoh]\n"
      "    controller.period: {from: 0.1, to: 0.2, count: 5}\n"
      "    plant.components.rotor.J: {from: 1, to: 100, count: 3, spacing: log}\n");
  REQUIRE(s.grid.size() == 3);
  CHECK(s.grid[0].values == std::vector<std::string>{"tustin", "zoh"});
  // 0.1 + 0.1 i / 4, each the shortest text of the double computed.
  CHECK(s.grid[1].values == std::vector<std::string>{"0.1", "0.125", "0.15", "0.175", "0.2"});
  CHECK(s.grid[2].values == std::vector<std::string>{"1", "10", "100"});
  CHECK(s.samples == 1);
  CHECK(SweepPlan(s).run_count() == 2 * 5 * 3);
}

TEST_CASE("a bad sweep section is named by file, line and key", "[sweep]") {
  CHECK_THROWS_WITH(parse_sweep("sweep:\n  draws:\n    plant.R: {distribution: gauss, min: 1, "
                                "max: 2}\n"),
                    Catch::Contains("s.yaml:3: sweep.draws.plant.R.distribution: unknown "
                                    "distribution 'gauss'"));
  CHECK_THROWS_WITH(parse_sweep("sweep:\n  draws:\n    plant.R: {distribution: uniform, min: 2, "
                                "max: 1}\n"),
                    Catch::Contains("s.yaml:3: sweep.draws.plant.R.max: must be above min"));
  CHECK_THROWS_WITH(parse_sweep("sweep:\n  samples: 2.5\n  noise_seed: per_run\n"),
                    Catch::Contains("s.yaml:2: sweep.samples: must be a whole number >= 1"));
  CHECK_THROWS_WITH(parse_sweep("sweep:\n  grid: {a.b: [1]}\n  samples: 3\n"),
                    Catch::Contains("sweep.samples: more than one sample needs draws"));
  CHECK_THROWS_WITH(parse_sweep("sweep:\n  grid:\n    a.b: {from: 1, to: 2, count: 1}\n"),
                    Catch::Contains("s.yaml:3: sweep.grid.a.b.count: must be a whole number >= 2"));
  CHECK_THROWS_WITH(parse_sweep("sweep:\n  grid: {a.b: [1]}\n  draws:\n    a.b: "
                                "{distribution: normal, mean: 1, std: 0.1}\n"),
                    Catch::Contains("'a.b' is both a grid key and a drawn key"));
  CHECK_THROWS_WITH(parse_sweep("sweep:\n  grid: {a.b: [1]}\n  keep: all\n"),
                    Catch::Contains("s.yaml:3: sweep.keep: unknown key 'keep'"));
}

TEST_CASE("run k is sample k / G at grid point k % G, the last grid key fastest", "[sweep]") {
  const SweepPlan plan(
      parse_sweep("sweep:\n  seed: 11\n  samples: 4\n"
                  "  grid: {a.x: [1, 2], a.y: [p, q, r]}\n"
                  "  draws:\n    b.z: {distribution: uniform, min: 0, max: 1}\n"));
  CHECK(plan.grid_points() == 6);
  CHECK(plan.run_count() == 24);
  CHECK(plan.keys() == std::vector<std::string>{"a.x", "a.y", "b.z"});
  const SweepRunPlan run = plan.run(6 * 2 + 4);  // sample 2, grid point 4 = (x 2, y q)
  CHECK(run.sample == 2);
  CHECK(value_of(run, "a.x").text == "2");
  CHECK(value_of(run, "a.y").text == "q");
  // The same draw at every grid point of a sample, another at the next sample.
  CHECK(value_of(plan.run(12), "b.z").text == value_of(run, "b.z").text);
  CHECK(value_of(plan.run(18), "b.z").text != value_of(run, "b.z").text);
  CHECK(run.assignments().front() == "a.x=2");
  CHECK(plan.is_numeric_factor("a.x"));
  CHECK_FALSE(plan.is_numeric_factor("a.y"));
  CHECK(plan.is_numeric_factor("b.z"));
}

TEST_CASE("a run's draws do not depend on how many runs the sweep has", "[sweep]") {
  const std::string section =
      "sweep:\n  seed: 5\n  noise_seed: per_run\n"
      "  draws:\n    m.R: {distribution: normal, mean: 10, std: 1}\n  samples: ";
  const SweepPlan small(parse_sweep(section + "3\n")), large(parse_sweep(section + "300\n"));
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(small.run(k).assignments() == large.run(k).assignments());
  }
  CHECK(large.keys().back() == kNoiseSeedKey);
  // A drawn value's text reads back as the double drawn.
  const SweepDraw& d = small.spec().draws[0];
  CHECK(std::stod(value_of(small.run(1), "m.R").text) == draw_value(d, 5, 1));
}

TEST_CASE("each distribution draws inside its support, around its median", "[sweep]") {
  const SweepPlan plan(parse_sweep(
      "sweep:\n  seed: 3\n  samples: 4000\n  draws:\n"
      "    u.x: {distribution: uniform, min: 2, max: 4}\n"
      "    n.x: {distribution: normal, mean: 1, std: 0.5}\n"
      "    l.x: {distribution: log_normal, median: 2, sigma: 0.3}\n"
      "    t.x: {distribution: truncated_normal, mean: 0, std: 1, min: 1.5, max: 3}\n"));
  std::size_t below[4] = {0, 0, 0, 0};
  double normal_sum = 0.0, normal_sum2 = 0.0;
  for (std::size_t k = 0; k < plan.run_count(); ++k) {
    const SweepRunPlan run = plan.run(k);
    const double u = drawn(run, "u.x"), n = drawn(run, "n.x"), l = drawn(run, "l.x"),
                 t = drawn(run, "t.x");
    REQUIRE((u >= 2.0 && u <= 4.0));
    REQUIRE(l > 0.0);
    REQUIRE((t >= 1.5 && t <= 3.0));
    below[0] += u < 3.0;
    below[1] += n < 1.0;
    below[2] += l < 2.0;
    // The median of N(0,1) truncated to [1.5, 3]: Phi^-1((Phi(1.5) + Phi(3)) / 2) = 1.82397.
    below[3] += t < 1.82397;
    normal_sum += n;
    normal_sum2 += n * n;
  }
  // Half of 4000 below each median, within 4 standard deviations (sqrt(4000) / 2 = 31.6).
  for (const std::size_t b : below) CHECK(std::abs(static_cast<double>(b) - 2000.0) < 4 * 31.7);
  const double mean = normal_sum / 4000.0;
  CHECK(mean == Approx(1.0).margin(4 * 0.5 / std::sqrt(4000.0)));
  CHECK(std::sqrt(normal_sum2 / 4000.0 - mean * mean) == Approx(0.5).epsilon(0.05));
}
