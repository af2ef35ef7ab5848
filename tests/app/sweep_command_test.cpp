// `cosim sweep` and `cosim sweep-merge` (app/sweep_command): sweep.csv the same bytes for 1
// and 2 threads and for 2 shards merged, a run of the sweep equal to a standalone `cosim
// run` with its --set values, sweep.json's statistics against a computation of the test's
// own on the written sweep.csv, a run the scenario refuses kept as a failed row, and the
// section's errors from `cosim validate`.
#include "app/sweep_command.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/csv_fields.hpp"
#include "cosim/assembly/scenario.hpp"
#include "cosim/assembly/sweep_plan.hpp"
#include "tests/app/scenario_text.hpp"
#include "tests/cosim_command.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
using namespace cosim::test;

namespace {

const std::string kSweep = COSIM_SOURCE_DIR "/scenarios/dc_motor/sweep_tolerances.yaml";
// 2 periods x 3 draws: 6 runs, a few seconds.
const std::vector<std::string> kSmall{"sweep.samples=3", "sweep.keep_traces=none"};

void sweep(const std::filesystem::path& out, unsigned threads,
           std::optional<Shard> shard = std::nullopt,
           const std::vector<std::string>& overrides = kSmall, const std::string& file = kSweep) {
  std::ostringstream terminal;
  SweepRequest request;
  request.run = {file, out, overrides};
  request.threads = threads;
  request.shard = shard;
  REQUIRE(sweep_command(request, terminal) == 0);
}

// sweep.csv as text fields: the header, then one vector per row.
std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& file) {
  std::istringstream in(read_text(file));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(csv_fields(line, "sweep.csv"));
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  REQUIRE(it != header.end());
  return static_cast<std::size_t>(it - header.begin());
}

double number(const std::string& text) {
  double v = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

}  // namespace

TEST_CASE("sweep.csv and sweep.json do not depend on the number of threads", "[sweep]") {
  const TempDir one, two;
  sweep(one.path(), 1);
  sweep(two.path(), 2);
  const std::string csv = read_text(one.path() / "sweep.csv");
  CHECK(csv == read_text(two.path() / "sweep.csv"));
  CHECK(read_text(one.path() / "sweep.json") == read_text(two.path() / "sweep.json"));
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 7);  // the header and 6 runs
}

TEST_CASE("a sweep's run equals cosim run with the run's --set values", "[sweep]") {
  const TempDir dir;
  sweep(dir.path() / "sweep", 2);
  const auto rows = csv_rows(dir.path() / "sweep" / "sweep.csv");
  const Scenario scenario = load_scenario(kSweep, kSmall);
  const SweepPlan plan(*scenario.sweep);
  for (const std::size_t k : {1u, 4u}) {
    // The standalone run: the executable, the sweep's own overrides and run k's values.
    std::string args = "run '" + kSweep + "' --out '" + (dir.path() / "alone").string() + "'";
    for (const std::string& a : kSmall) args += " --set " + a;
    for (const std::string& a : plan.run(k).assignments()) args += " --set " + a;
    const CommandOutcome o = run_cosim(dir, args);
    REQUIRE(o.exit_status <= 1);
    const auto summary = nlohmann::json::parse(read_text(dir.path() / "alone" / "summary.json"));
    const std::vector<std::string>& header = rows[0];
    const std::vector<std::string>& row = rows[k + 1];
    CHECK(row[0] == std::to_string(k));
    CHECK(row[column(header, "status")] == summary.at("status").get<std::string>());
    for (const auto& [name, value] : summary.at("metrics").items()) {
      INFO("run " << k << ": " << name);
      const std::string& text = row[column(header, name)];
      if (value.is_null()) {
        CHECK(text.empty());
      } else {
        CHECK(number(text) == value.get<double>());  // bit for bit
      }
    }
  }
}

TEST_CASE("sweep.json's statistics agree with sweep.csv", "[sweep]") {
  const TempDir dir;
  sweep(dir.path(), 2, std::nullopt, {"sweep.samples=6", "sweep.keep_traces=none"});
  const auto rows = csv_rows(dir.path() / "sweep.csv");
  const auto json = nlohmann::json::parse(read_text(dir.path() / "sweep.json"));
  const std::vector<std::string>& header = rows[0];
  const std::size_t n = rows.size() - 1;
  REQUIRE(n == 12);
  REQUIRE(json.at("runs") == n);
  // The pass rate: runs with status ok, and Wilson's score interval from its formula.
  const auto ok =
      static_cast<std::size_t>(std::count_if(rows.begin() + 1, rows.end(), [&](const auto& r) {
        return r[column(header, "status")] == "ok";
      }));
  const double runs = static_cast<double>(n);
  const double p = static_cast<double>(ok) / runs, z = 1.959963984540054, z2 = z * z;
  const double centre = (p + z2 / (2.0 * runs)) / (1.0 + z2 / runs);
  const double half =
      z / (1.0 + z2 / runs) * std::sqrt(p * (1.0 - p) / runs + z2 / (4.0 * runs * runs));
  CHECK(json.at("pass_rate").at("passed") == ok);
  CHECK(json.at("pass_rate").at("wilson_95").at("low").get<double>() ==
        Approx(std::max(0.0, centre - half)).epsilon(1e-12));
  CHECK(json.at("pass_rate").at("wilson_95").at("high").get<double>() ==
        Approx(std::min(1.0, centre + half)).epsilon(1e-12));
  // The peak's percentiles: the sorted column at (n - 1) p / 100, interpolated.
  std::vector<double> peak;
  for (std::size_t i = 1; i < rows.size(); ++i)
    peak.push_back(number(rows[i][column(header, "peak")]));
  std::sort(peak.begin(), peak.end());
  for (const double q : {5.0, 50.0, 95.0}) {
    const double at = (runs - 1.0) * q / 100.0;
    const auto lo = static_cast<std::size_t>(at);
    const double expected =
        peak[lo] + (peak[std::min(lo + 1, n - 1)] - peak[lo]) * (at - static_cast<double>(lo));
    const std::string key = q == 5.0 ? "p5" : q == 50.0 ? "p50" : "p95";
    CHECK(json.at("metrics").at("peak").at(key).get<double>() == Approx(expected).epsilon(1e-14));
  }
  // The peak spec's worst run is the run of the highest peak.
  const auto& spec = json.at("specs").at(1);
  CHECK(spec.at("spec") == "peak <= 12");
  CHECK(spec.at("worst").at("value").get<double>() == peak.back());
  const std::size_t worst = spec.at("worst").at("run");
  CHECK(number(rows[worst + 1][column(header, "peak")]) == peak.back());
  // Every drawn key has a rank correlation with the peak, in [-1, 1].
  for (const char* key : {"plant.components.motor.R", "plant.components.rotor.J"}) {
    const double rho = json.at("sensitivity").at(key).at("peak").at("spearman");
    CHECK(std::abs(rho) <= 1.0);
  }
}

TEST_CASE("two shards merged give the bytes of one sweep", "[sweep]") {
  const TempDir dir;
  const std::vector<std::string> worst{"sweep.samples=3"};  // keep_traces: worst
  sweep(dir.path() / "whole", 2, std::nullopt, worst);
  sweep(dir.path() / "s1", 1, Shard{1, 2}, worst);
  sweep(dir.path() / "s2", 1, Shard{2, 2}, worst);
  std::ostringstream terminal;
  REQUIRE(sweep_merge_command({dir.path() / "s2", dir.path() / "s1"}, dir.path() / "merged",
                              terminal) == 0);
  CHECK(read_text(dir.path() / "merged" / "sweep.csv") ==
        read_text(dir.path() / "whole" / "sweep.csv"));
  CHECK(read_text(dir.path() / "merged" / "sweep.json") ==
        read_text(dir.path() / "whole" / "sweep.json"));
  // Shard 1 holds the even runs; the merge copied each spec's worst run's trace.
  CHECK(csv_rows(dir.path() / "s1" / "sweep.csv")[2][0] == "2");
  const auto json = nlohmann::json::parse(read_text(dir.path() / "merged" / "sweep.json"));
  REQUIRE_FALSE(json.at("kept_traces").empty());
  for (const auto& k : json.at("kept_traces")) {
    CHECK(std::filesystem::exists(dir.path() / "merged" / k.at("folder").get<std::string>() /
                                  "trace.csv"));
  }
  // A shard missing is refused, naming what is missing.
  CHECK_THROWS_WITH(sweep_merge_command({dir.path() / "s1"}, dir.path() / "m2", terminal),
                    Catch::Contains("1 of 2 shards given"));
}

TEST_CASE("a run the scenario refuses is a failed row, not a stopped sweep", "[sweep]") {
  const TempDir dir;
  // J uniform on [-0.5, 1.5]: about a quarter of the draws are negative inertias.
  const auto file = dir.write("tiny.yaml", kTinyScenario +
                                               "sweep:\n  samples: 12\n  draws:\n"
                                               "    plant.components.rotor.J: {distribution: "
                                               "uniform, min: -0.5, max: 1.5}\n");
  sweep(dir.path() / "out", 2, std::nullopt, {}, file.string());
  const auto rows = csv_rows(dir.path() / "out" / "sweep.csv");
  REQUIRE(rows.size() == 13);
  const std::size_t status = column(rows[0], "status"),
                    j = column(rows[0], "plant.components.rotor.J");
  std::size_t failed = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const bool negative = number(rows[i][j]) <= 0.0;
    INFO("run " << rows[i][0] << ": J = " << rows[i][j]);
    CHECK((rows[i][status] == "failed") == negative);
    if (negative) CHECK_THAT(rows[i].back(), Catch::Contains("rotor.J: must be > 0"));
    failed += negative;
  }
  CHECK(failed > 0);
  const auto json = nlohmann::json::parse(read_text(dir.path() / "out" / "sweep.json"));
  CHECK(json.at("status_counts").at("failed") == failed);
}

TEST_CASE("validate checks the sweep section and every grid point", "[sweep]") {
  const TempDir dir;
  const auto good = dir.write("good.yaml", kTinyScenario +
                                               "sweep:\n  grid:\n    controller.period: [0.1, "
                                               "0.05]\n");
  CommandOutcome o = run_cosim(dir, "validate '" + good.string() + "'");
  CHECK(o.exit_status == 0);
  CHECK_THAT(o.stdout_text, Catch::Contains("2 sweep runs"));
  const auto bad_key =
      dir.write("key.yaml", kTinyScenario + "sweep:\n  grid:\n    controller.perod: [0.1]\n");
  o = run_cosim(dir, "validate '" + bad_key.string() + "'");
  CHECK(o.exit_status == 2);
  CHECK_THAT(o.stderr_text, Catch::Contains("sweep: grid point 0 (controller.perod=0.1)"));
  CHECK_THAT(o.stderr_text, Catch::Contains("unknown key 'perod'"));
  const auto bad_draw =
      dir.write("draw.yaml", kTinyScenario +
                                 "sweep:\n  draws:\n    plant.components.rotor.J: "
                                 "{distribution: uniform, min: 1}\n");
  o = run_cosim(dir, "validate '" + bad_draw.string() + "'");
  CHECK(o.exit_status == 2);
  CHECK_THAT(o.stderr_text,
             Catch::Contains("draw.yaml:33: sweep.draws.plant.components.rotor.J.max: missing"));
  // A sweep without its section is bad input, and writes nothing.
  o = run_cosim(dir, "sweep '" + dir.write("none.yaml", kTinyScenario).string() + "' --out '" +
                         (dir.path() / "none").string() + "'");
  CHECK(o.exit_status == 2);
  CHECK_THAT(o.stderr_text, Catch::Contains("no sweep section"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "none"));
}

TEST_CASE("resume runs only the runs an interrupted sweep's partial file lacks", "[sweep]") {
  const TempDir dir;
  sweep(dir.path() / "whole", 2);
  // What a sweep killed after 3 of its 6 runs leaves: its identity, the header and the
  // runs it finished in the order they finished, the last line cut short by the kill.
  const std::filesystem::path cut = dir.path() / "cut";
  std::filesystem::create_directories(cut);
  const auto whole = csv_rows(dir.path() / "whole" / "sweep.csv");
  std::istringstream lines(read_text(dir.path() / "whole" / "sweep.csv"));
  std::vector<std::string> text;
  for (std::string line; std::getline(lines, line);) text.push_back(line);
  // Run 4's error field says where it came from: a run read back is not run again.
  const std::string run4 = text[5] + "X";  // its empty error field, the last, becomes "X"
  std::ofstream(cut / "sweep.partial.csv") << text[0] << "\n"
                                           << text[3] << "\n"
                                           << run4 << "\n"
                                           << text[1] << "\n"
                                           << text[2].substr(0, 9);
  const auto json = nlohmann::json::parse(read_text(dir.path() / "whole" / "sweep.json"));
  nlohmann::json identity;
  for (const char* key :
       {"scenario", "scenario_file", "scenario_sha256", "overrides", "sweep", "cosim_version"}) {
    identity[key] = json.at(key);
  }
  identity["shard"] = nullptr;
  std::ofstream(cut / "sweep.partial.json") << identity.dump(2) << "\n";

  std::ostringstream terminal;
  SweepRequest request;
  request.run = {kSweep, cut, kSmall};
  request.threads = 2;
  request.resume = true;
  REQUIRE(sweep_command(request, terminal) == 0);
  CHECK_THAT(terminal.str(),
             Catch::Contains("resumed     3 runs from") && Catch::Contains("ran the other 3"));
  const auto resumed = csv_rows(cut / "sweep.csv");
  REQUIRE(resumed.size() == whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) {
    std::vector<std::string> expected = whole[i];
    if (i == 5) expected.back() = "X";  // run 4, from the partial file
    CHECK(resumed[i] == expected);
  }
  CHECK_FALSE(std::filesystem::exists(cut / "sweep.partial.csv"));
  CHECK_FALSE(std::filesystem::exists(cut / "sweep.partial.json"));
  // Another sweep's partial results are refused, not mixed in.
  std::ofstream(cut / "sweep.partial.csv") << text[0] << "\n";
  std::ofstream(cut / "sweep.partial.json") << identity.dump(2) << "\n";
  request.run.overrides = {"sweep.samples=3", "sweep.keep_traces=none", "sweep.seed=9"};
  CHECK_THROWS_WITH(sweep_command(request, terminal), Catch::Contains("another sweep's results"));
}

TEST_CASE("keep_traces all lists every run that wrote its files, in run order", "[sweep]") {
  const TempDir dir;
  const auto file = dir.write("tiny.yaml", kTinyScenario +
                                               "sweep:\n  samples: 6\n  keep_traces: all\n"
                                               "  draws:\n    plant.components.rotor.J: "
                                               "{distribution: uniform, min: -0.5, max: 1.5}\n");
  sweep(dir.path() / "one", 1, std::nullopt, {}, file.string());
  sweep(dir.path() / "two", 2, std::nullopt, {}, file.string());
  CHECK(read_text(dir.path() / "one" / "sweep.json") ==
        read_text(dir.path() / "two" / "sweep.json"));
  const auto rows = csv_rows(dir.path() / "two" / "sweep.csv");
  const auto json = nlohmann::json::parse(read_text(dir.path() / "two" / "sweep.json"));
  std::vector<std::size_t> expected;  // the runs that were built (a refused J writes nothing)
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][column(rows[0], "status")] != "failed") expected.push_back(i - 1);
  }
  std::vector<std::size_t> kept;
  for (const auto& k : json.at("kept_traces")) {
    kept.push_back(k.at("run"));
    CHECK(std::filesystem::exists(dir.path() / "two" / k.at("folder").get<std::string>() /
                                  "summary.json"));
  }
  CHECK(kept == expected);
}
