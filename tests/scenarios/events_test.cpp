// Threshold events (the scenario's events key): crossing times located by CVODE's root
// finding against closed forms, a stop event truncating the run, the direction rule, the
// solver fallback, and the bad entries.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "cosim/core/error.hpp"
#include "tests/scenarios/finished_run.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;

namespace {

// A lag y' = (v - y) / tau (tau = 0.1 s) in open loop: the set-point drives v. The
// tolerances are tight so that the located times are good to well below 1e-9 s (an error
// in y of rtol |y| moves a crossing by that over |y'|, here about 5 / s). The first event
// is on line 14.
std::string lag_with_events(const std::string& method, const std::string& setpoint,
                            const std::string& events, const std::string& initial = "0.0",
                            const std::string& duration = "1.0") {
  return "name: lag\nduration: " + duration + "\nlog_period: 0.01\nsolver: {method: " + method +
         ", rtol: 1.0e-10, atol: 1.0e-12}\nplant:\n  components:\n"
         "    converter: {type: converter, tau: 0.1}\n  inputs:\n    v: converter.v\n"
         "  output: converter.u\n  initial_state: {converter.u: " +
         initial + "}\nsetpoint: " + setpoint + "\nevents:\n" + events;
}

const std::string kStep = "{type: step, value: 2.0}";
// y = K (1 - exp(-t / tau)) with K = 2, tau = 0.1 s reaches V = 1.5 at
// t = -tau ln(1 - V / K) = 0.1 ln 4 = 0.138629436... s.
const double kStepCrossing_s = -0.1 * std::log(1.0 - 1.5 / 2.0);

}  // namespace

TEST_CASE("a lag's step response crosses a level at -tau ln(1 - V / K)", "[scenarios][events]") {
  const test::TempDir dir;
  const test::FinishedRun r = test::run_to_end(dir.write(
      "step.yaml",
      lag_with_events("auto", kStep,
                      "  - {name: half, signal: converter.u, above: 1.5, action: record}\n"
                      // y rises through 1.0 and never falls: a below event never fires.
                      "  - {name: falling, signal: converter.u, below: 1.0, action: record}\n"
                      // y never reaches K.
                      "  - {name: beyond, signal: converter.u, above: 2.5, action: record}\n")));
  REQUIRE(r.stats.events.size() == 3);
  CHECK(r.stats.events[0].name == "half");
  REQUIRE(r.stats.events[0].times_s.size() == 1);
  CHECK(r.stats.events[0].times_s[0] == Approx(kStepCrossing_s).margin(1e-9));
  CHECK(r.stats.events[1].times_s.empty());
  CHECK(r.stats.events[2].times_s.empty());
  CHECK_FALSE(r.stats.stopped_by.has_value());
  // record lets the run go on to its duration.
  CHECK(r.trace.t_s.back() == Approx(1.0).margin(1e-12));
  // Under auto a linear plant with a step input would take the exact path; events need CVODE.
  REQUIRE(r.stats.solver.has_value());
  CHECK_FALSE(r.stats.solver->exact);
  CHECK(r.stats.solver->reason == "scenario events need root finding");
}

TEST_CASE("a stop event ends the run at the crossing, the trace's last row",
          "[scenarios][events]") {
  const test::TempDir dir;
  const test::FinishedRun r = test::run_to_end(dir.write(
      "stop.yaml",
      lag_with_events("cvode", kStep,
                      "  - {name: overshoot, signal: converter.u, above: 1.5, action: stop}\n")));
  REQUIRE(r.stats.stopped_by.has_value());
  CHECK(r.stats.stopped_by->name == "overshoot");
  CHECK(r.stats.stopped_by->time_s == Approx(kStepCrossing_s).margin(1e-9));
  REQUIRE(r.stats.events.size() == 1);
  REQUIRE(r.stats.events[0].times_s.size() == 1);
  CHECK(r.stats.events[0].times_s[0] == r.stats.stopped_by->time_s);
  // The log points up to 0.13 s, then the crossing (0.1386 s), where y = V.
  REQUIRE(r.trace.t_s.size() == 15);
  CHECK(r.trace.t_s[13] == Approx(0.13).margin(1e-12));
  CHECK(r.trace.t_s.back() == Approx(kStepCrossing_s).margin(1e-9));
  CHECK(r.trace.y.back() == Approx(1.5).margin(1e-8));
}

TEST_CASE("record lists every crossing of a lag's sine response at closed-form times",
          "[scenarios][events]") {
  // y' = (u - y) / tau with u = sin(w t), w = 10 rad/s, tau = 0.1 s (w tau = 1): the
  // periodic solution y = sin(w t - atan(w tau)) / sqrt(1 + (w tau)^2)
  // = sin(10 t - pi / 4) / sqrt(2), which starts at y(0) = -1/2 (the initial state, so no
  // transient). y = 1/2 where sin(10 t - pi / 4) = 1 / sqrt(2): rising at
  // 10 t - pi / 4 = pi / 4 + 2 pi k, t = pi / 20 + k pi / 5; falling at
  // 10 t - pi / 4 = 3 pi / 4 + 2 pi k, t = pi / 10 + k pi / 5. Three of each within 2 s.
  const test::TempDir dir;
  const test::FinishedRun r = test::run_to_end(dir.write(
      "sine.yaml",
      lag_with_events("auto", "{type: sine, amplitude: 1.0, omega: 10.0}",
                      "  - {name: up, signal: converter.u, above: 0.5, action: record}\n"
                      "  - {name: down, signal: converter.u, below: 0.5, action: record}\n",
                      "-0.5", "2.0")));
  constexpr double pi = std::numbers::pi;
  REQUIRE(r.stats.events.size() == 2);
  const std::vector<double>& up = r.stats.events[0].times_s;
  const std::vector<double>& down = r.stats.events[1].times_s;
  REQUIRE(up.size() == 3);
  REQUIRE(down.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(up[k] == Approx(pi / 20.0 + static_cast<double>(k) * pi / 5.0).margin(1e-9));
    CHECK(down[k] == Approx(pi / 10.0 + static_cast<double>(k) * pi / 5.0).margin(1e-9));
  }
  CHECK(r.trace.t_s.back() == Approx(2.0).margin(1e-12));
}

TEST_CASE("solver.method exact with events is refused", "[scenarios][events]") {
  const test::TempDir dir;
  const auto file = dir.write(
      "exact.yaml",
      lag_with_events("exact", kStep,
                      "  - {name: half, signal: converter.u, above: 1.5, action: record}\n"));
  CHECK_THROWS_WITH(ScenarioRun(load_scenario(file)),
                    file.string() +
                        ":4: solver.method: exact does not apply: scenario events need root "
                        "finding");
}

TEST_CASE("bad event entries name the file, the line and the key", "[scenarios][events]") {
  const test::TempDir dir;
  const auto message = [&](const std::string& events) {
    const auto file = dir.write("bad.yaml", lag_with_events("auto", kStep, events));
    try {
      ScenarioRun run(load_scenario(file));
    } catch (const InputError& e) {
      const std::string text = e.what();
      const std::string prefix = file.string() + ":";
      return text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : "(no file) " + text;
    }
    return std::string("(no error)");
  };
  const std::string ok = "  - {name: a, signal: converter.u, above: 1.5, action: record}\n";
  CHECK(message("  - {name: a, signal: rotor.w, above: 1.5, action: stop}\n") ==
        "14: events.0.signal: 'rotor.w' is not a plant output (outputs: converter.u)");
  CHECK(message("  - {name: a, signal: converter.u, above: 1.5, below: 0.5, action: stop}\n") ==
        "14: events.0.below: give one of above and below, not both");
  CHECK(message(ok + "  - {name: b, signal: converter.u, action: stop}\n") ==
        "15: events.1: an event needs one of above and below");
  CHECK(message("  - {name: a, signal: converter.u, above: 1.5, action: halt}\n") ==
        "14: events.0.action: unknown action 'halt' (known: stop, record)");
  CHECK(message("  - {signal: converter.u, above: 1.5, action: stop}\n") ==
        "14: events.0.name: missing (required)");
  CHECK(message(ok + "  - {name: a, signal: converter.u, below: 0.5, action: stop}\n") ==
        "15: events.1.name: 'a' names an event already");
  CHECK(message("  - {name: a, signal: converter.u, above: 1.5, action: stop, when: 1}\n")
            .find("14: events.0.when: unknown key 'when'") == 0);
}

TEST_CASE("a held command that jumps an output through a level is an event at the tick",
          "[scenarios][events]") {
  // y = u (a saturation far from its limits, feeding a lag that gives the plant its state)
  // under u(k) = r - y(k) with r = 1, at T = 0.1 s: y(k) is the command held before tick
  // k, so u = 1, 0, 1, 0, ...; y jumps up through 0.5 at the even ticks 0, 0.2, .., 1.0
  // and down at the odd ones, where no step of the solver sees it.
  const std::string loop =
      "name: toggle\nduration: 1.0\nlog_period: 0.05\nplant:\n  components:\n"
      "    limit: {type: saturation, lower: -10.0, upper: 10.0}\n"
      "    converter: {type: converter, tau: 0.1}\n"
      "  connections:\n    - limit.y -> converter.v\n"
      "  inputs:\n    u: limit.u\n  output: limit.y\n"
      "controller: {type: transfer_function, period: 0.1, num: [1.0], den: [1.0]}\n"
      "setpoint: {type: step, value: 1.0}\nevents:\n";
  const test::TempDir dir;
  const test::FinishedRun r = test::run_to_end(dir.write(
      "toggle.yaml", loop + "  - {name: up, signal: limit.y, above: 0.5, action: record}\n"
                            "  - {name: down, signal: limit.y, below: 0.5, action: record}\n"));
  REQUIRE(r.stats.events.size() == 2);
  const std::vector<double>& up = r.stats.events[0].times_s;
  const std::vector<double>& down = r.stats.events[1].times_s;
  REQUIRE(up.size() == 6);
  REQUIRE(down.size() == 5);
  for (std::size_t k = 0; k < up.size(); ++k) {
    CHECK(up[k] == Approx(0.2 * static_cast<double>(k)).margin(1e-12));
  }
  for (std::size_t k = 0; k < down.size(); ++k) {
    CHECK(down[k] == Approx(0.1 + 0.2 * static_cast<double>(k)).margin(1e-12));
  }
  // A stop event there ends the run at the tick, after its row.
  const test::FinishedRun stopped = test::run_to_end(dir.write(
      "toggle_stop.yaml", loop + "  - {name: off, signal: limit.y, below: 0.5, action: stop}\n"));
  REQUIRE(stopped.stats.stopped_by.has_value());
  CHECK(stopped.stats.stopped_by->time_s == Approx(0.1).margin(1e-12));
  CHECK(stopped.trace.t_s.back() == Approx(0.1).margin(1e-12));
  CHECK(stopped.trace.y.back() == 0.0);
}
