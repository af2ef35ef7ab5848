// `cosim run` on a scenario with threshold events: what the terminal summary, summary.json
// and trace.csv say about a stop event and a record event.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/cosim_command.hpp"
#include "tests/temp_dir.hpp"

using cosim::test::read_text;
using cosim::test::run_cosim;
using cosim::test::TempDir;

namespace {

// A lag y' = (v - y) / tau, tau = 0.1 s, under a step of K = 2: y = K (1 - exp(-t / tau))
// crosses 1.0 at t = -tau ln(1 - 1/2) = 0.1 ln 2 (recorded) and 1.5 at
// t = -tau ln(1 - 3/4) = 0.1 ln 4 (the stop).
const std::string kLagScenario = R"(name: lag_events
duration: 1.0
log_period: 0.01
solver: {rtol: 1.0e-10, atol: 1.0e-12}
plant:
  components:
    converter: {type: converter, tau: 0.1}
  inputs:
    v: converter.v
  output: converter.u
setpoint: {type: step, value: 2.0}
events:
  - {name: half, signal: converter.u, above: 1.0, action: record}
  - {name: overshoot, signal: converter.u, above: 1.5, action: stop}
)";

// The last line's first field of a CSV text.
double last_row_time(const std::string& csv) {
  std::istringstream lines(csv);
  std::string line, last;
  while (std::getline(lines, line)) {
    if (!line.empty()) last = line;
  }
  return std::stod(last.substr(0, last.find(',')));
}

}  // namespace

TEST_CASE("cosim run reports the events and the stop in its summary and summary.json",
          "[exe][events]") {
  const TempDir dir;
  const auto out = dir.path() / "out";
  const auto o = run_cosim(dir, "run '" + dir.write("lag.yaml", kLagScenario).string() +
                                    "' --out '" + out.string() + "'");
  REQUIRE(o.exit_status == 0);
  const double half_s = 0.1 * std::log(2.0);
  const double stop_s = 0.1 * std::log(4.0);
  // The terminal prints 9 digits; the last may differ by the located time's error.
  CHECK_THAT(o.stdout_text, Catch::Contains("event       half (converter.u above 1, record): 1 "
                                            "crossing at t = 0.06931471"));
  CHECK_THAT(o.stdout_text, Catch::Contains("stopped     by event 'overshoot' at t = 0.13862943"));
  CHECK_THAT(o.stdout_text, Catch::Contains(" s (duration 1 s)\n"));
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  REQUIRE(summary.at("events").size() == 2);
  const auto& half = summary.at("events").at(0);
  CHECK(half.at("name") == "half");
  CHECK(half.at("signal") == "converter.u");
  CHECK(half.at("above") == 1.0);
  CHECK(half.at("action") == "record");
  REQUIRE(half.at("crossings_s").size() == 1);
  CHECK(half.at("crossings_s").at(0).get<double>() == Approx(half_s).margin(1e-9));
  const auto& overshoot = summary.at("events").at(1);
  CHECK(overshoot.at("action") == "stop");
  REQUIRE(overshoot.at("crossings_s").size() == 1);
  CHECK(overshoot.at("crossings_s").at(0).get<double>() == Approx(stop_s).margin(1e-9));
  CHECK(summary.at("stopped_by").at("event") == "overshoot");
  CHECK(summary.at("stopped_by").at("time_s").get<double>() == Approx(stop_s).margin(1e-9));
  CHECK(last_row_time(read_text(out / "trace.csv")) == Approx(stop_s).margin(1e-9));
}

TEST_CASE("summary.json has no events keys for a scenario without events", "[exe][events]") {
  const TempDir dir;
  const auto out = dir.path() / "out";
  std::string plain = kLagScenario.substr(0, kLagScenario.find("events:"));
  const auto o = run_cosim(
      dir, "run '" + dir.write("plain.yaml", plain).string() + "' --out '" + out.string() + "'");
  REQUIRE(o.exit_status == 0);
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  CHECK_FALSE(summary.contains("events"));
  CHECK_FALSE(summary.contains("stopped_by"));
  CHECK_THAT(o.stdout_text, !Catch::Contains("stopped "));
}
