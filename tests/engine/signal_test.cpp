#include "cosim/engine/signal.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cosim/core/error.hpp"

using namespace cosim;

namespace {

std::vector<Breakpoint> breakpoints_of(const Signal& signal, double horizon_s) {
  std::vector<Breakpoint> out;
  signal.append_breakpoints(horizon_s, out);
  return out;
}

void check_breakpoint(const Breakpoint& b, double time_s, bool jumps) {
  CHECK(b.time_s == time_s);
  CHECK(b.jumps == jumps);
}

// Just below t, far enough that a linear segment of slope O(1) moves by less than 1e-9.
double just_before(double t_s) { return t_s - 1e-12; }

}  // namespace

TEST_CASE("a constant is the same at every time and has no breakpoints", "[signal]") {
  const SignalPtr c = constant_signal(2.5);
  CHECK(c->value(-1.0) == 2.5);
  CHECK(c->value(0.0) == 2.5);
  CHECK(c->value(1e6) == 2.5);
  CHECK(breakpoints_of(*c, 10.0).empty());
}

TEST_CASE("a step holds its initial value before its time and its final value from it on",
          "[signal]") {
  const SignalPtr s = step_signal(3.0, 2.0, -1.0);
  CHECK(s->value(0.0) == -1.0);
  CHECK(s->value(just_before(2.0)) == -1.0);
  CHECK(s->value(2.0) == 3.0);  // right-continuous
  CHECK(s->value(7.0) == 3.0);
  CHECK(step_signal(4.0, 1.0)->value(0.5) == 0.0);  // default initial value

  const auto in_horizon = breakpoints_of(*s, 10.0);
  REQUIRE(in_horizon.size() == 1);
  check_breakpoint(in_horizon[0], 2.0, true);
  CHECK(breakpoints_of(*s, 1.0).empty());                        // after the horizon
  CHECK(breakpoints_of(*step_signal(1.0, -0.5), 10.0).empty());  // before time 0
}

TEST_CASE("a step at time 0 is a jump at 0 unless it does not change the value", "[signal]") {
  const auto changing = breakpoints_of(*step_signal(1.0, 0.0), 5.0);
  REQUIRE(changing.size() == 1);
  check_breakpoint(changing[0], 0.0, true);
  CHECK(breakpoints_of(*step_signal(1.0, 0.0, 1.0), 5.0).empty());
}

TEST_CASE("a ramp is flat before its start, linear after, and kinks at the start", "[signal]") {
  const SignalPtr r = ramp_signal(2.0, 1.0, 0.5);
  CHECK(r->value(0.0) == 0.5);
  CHECK(r->value(1.0) == 0.5);
  CHECK(r->value(3.0) == Approx(0.5 + 2.0 * (3.0 - 1.0)));
  CHECK(ramp_signal(-3.0)->value(2.0) == Approx(-6.0));  // defaults: start 0, from 0

  const auto b = breakpoints_of(*r, 10.0);
  REQUIRE(b.size() == 1);
  check_breakpoint(b[0], 1.0, false);
  CHECK(breakpoints_of(*ramp_signal(0.0, 1.0, 4.0), 10.0).empty());  // a flat ramp is constant
}

TEST_CASE("a sine is offset + amplitude sin(omega t + phase) and is smooth", "[signal]") {
  const double amplitude = 2.0, omega = 3.0, phase = 0.5, offset = 1.0;
  const SignalPtr s = sine_signal(amplitude, omega, phase, offset);
  for (const double t : {0.0, 0.1, 1.7, 12.3}) {
    CHECK(s->value(t) == Approx(offset + amplitude * std::sin(omega * t + phase)));
  }
  CHECK(sine_signal(1.0, 2.0)->value(0.25) == Approx(std::sin(0.5)));  // defaults
  CHECK(breakpoints_of(*s, 10.0).empty());
}

TEST_CASE("a sum adds its terms' values and reports their breakpoints", "[signal]") {
  const SignalPtr s =
      sum_signal({step_signal(1.0, 2.0), ramp_signal(0.5, 1.0), constant_signal(-3.0)});
  CHECK(s->value(0.0) == -3.0);
  CHECK(s->value(1.5) == Approx(0.5 * 0.5 - 3.0));
  CHECK(s->value(2.0) == Approx(1.0 + 0.5 * 1.0 - 3.0));
  CHECK(sum_signal({})->value(1.0) == 0.0);

  const auto b = breakpoints_of(*s, 10.0);
  REQUIRE(b.size() == 2);
  check_breakpoint(b[0], 2.0, true);
  check_breakpoint(b[1], 1.0, false);
}

TEST_CASE("a table interpolates linearly and is constant outside its points", "[signal]") {
  // 0 -> 2 over [0, 1], jump to 5 at 1, 5 -> 1 over [1, 3].
  const SignalPtr t = table_signal({0.0, 1.0, 1.0, 3.0}, {0.0, 2.0, 5.0, 1.0});
  CHECK(t->value(-1.0) == 0.0);
  CHECK(t->value(0.0) == 0.0);
  CHECK(t->value(0.25) == Approx(0.5));
  CHECK(t->value(just_before(1.0)) == Approx(2.0));
  CHECK(t->value(1.0) == 5.0);  // right-continuous: after the jump
  CHECK(t->value(2.0) == Approx(3.0));
  CHECK(t->value(3.0) == 1.0);
  CHECK(t->value(100.0) == 1.0);
  CHECK(table_signal({2.0}, {7.0})->value(0.0) == 7.0);  // one point: a constant
  CHECK(table_signal({2.0}, {7.0})->value(9.0) == 7.0);
}

TEST_CASE("a table reports its jumps and the points where its slope changes", "[signal]") {
  const SignalPtr t = table_signal({0.0, 1.0, 1.0, 3.0}, {0.0, 2.0, 5.0, 1.0});
  const auto b = breakpoints_of(*t, 10.0);
  REQUIRE(b.size() == 3);
  check_breakpoint(b[0], 0.0, false);  // flat before the table, slope 2 after
  check_breakpoint(b[1], 1.0, true);
  check_breakpoint(b[2], 3.0, false);  // slope -2 before, flat after
  CHECK(breakpoints_of(*t, 2.0).size() == 2);

  // Collinear points: the middle one is neither a jump nor a kink.
  const auto straight = breakpoints_of(*table_signal({1.0, 2.0, 4.0}, {1.0, 2.0, 4.0}), 10.0);
  REQUIRE(straight.size() == 2);
  check_breakpoint(straight[0], 1.0, false);
  check_breakpoint(straight[1], 4.0, false);

  // A repeated time with an unchanged value is a kink here, not a jump.
  const auto kink = breakpoints_of(*table_signal({0.0, 1.0, 1.0, 2.0}, {0.0, 1.0, 1.0, 1.0}), 1.5);
  REQUIRE(kink.size() == 2);
  check_breakpoint(kink[1], 1.0, false);
}

TEST_CASE("an impulse has no value and reports its area and time once, also inside a sum",
          "[signal]") {
  const SignalPtr impulse = impulse_signal(2.5, 0.3);
  CHECK(impulse->value(0.3) == 0.0);
  CHECK(breakpoints_of(*impulse, 1.0).empty());
  const SignalPtr s = sum_signal({step_signal(1.0, 0.0), impulse, impulse_signal(-1.0, 5.0)});
  CHECK(s->value(0.3) == 1.0);
  std::vector<Impulse> impulses;
  s->append_impulses(1.0, impulses);  // the second impulse is past the horizon
  REQUIRE(impulses.size() == 1);
  CHECK(impulses[0].time_s == 0.3);
  CHECK(impulses[0].area == 2.5);
  std::vector<Impulse> none;
  impulse_signal(0.0, 0.3)->append_impulses(1.0, none);  // zero area: nothing to apply
  CHECK(none.empty());
}

TEST_CASE("bad tables and non-finite parameters are input errors", "[signal]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(table_signal({}, {}), InputError);
  CHECK_THROWS_AS(table_signal({0.0, 1.0}, {1.0}), InputError);
  CHECK_THROWS_AS(table_signal({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}), InputError);
  CHECK_THROWS_AS(table_signal({0.0, nan}, {1.0, 2.0}), InputError);
  CHECK_THROWS_AS(table_signal({0.0, 1.0}, {inf, 2.0}), InputError);
  CHECK_THROWS_AS(constant_signal(nan), InputError);
  CHECK_THROWS_AS(step_signal(1.0, inf), InputError);
  CHECK_THROWS_AS(ramp_signal(nan), InputError);
  CHECK_THROWS_AS(sine_signal(1.0, inf), InputError);
  CHECK_THROWS_AS(sum_signal({constant_signal(1.0), nullptr}), InputError);
  CHECK_THROWS_AS(impulse_signal(nan), InputError);
}

TEST_CASE("sample_index counts samples robustly where t / T rounds below a whole number",
          "[signal]") {
  CHECK(0.3 / 0.1 < 3.0);  // the rounding the index must not fall for
  CHECK(sample_index(0.3, 0.1) == 3);
  CHECK(sample_index(0.35, 0.1) == 3);
  CHECK(sample_index(0.0999, 0.1) == 0);
  CHECK(sample_index(7.0, 1.0) == 7);
  CHECK(sample_index(-0.05, 0.1) == -1);
}

TEST_CASE("alternating is exactly (-1)^k at t = k T, held over the period, 0 before 0",
          "[signal]") {
  const SignalPtr s = alternating_signal(2.0, 0.1);
  for (int k = 0; k <= 40; ++k) {
    INFO("k = " << k);
    const double expected = k % 2 == 0 ? 2.0 : -2.0;
    CHECK(s->value(k * 0.1) == expected);
    CHECK(s->value(k * 0.1 + 0.05) == expected);
  }
  CHECK(s->value(-0.05) == 0.0);
  const auto b = breakpoints_of(*s, 0.3);
  REQUIRE(b.size() == 4);             // 0, 0.1, 0.2, 0.3: every sample jumps
  CHECK(b[3].time_s == Approx(0.3));  // the horizon's sample, although 3 * 0.1 > 0.3
  CHECK(b[3].time_s <= 0.3);
  CHECK(b[3].jumps);
}

TEST_CASE("geometric is exactly a^k at t = k T and jumps only where the value changes",
          "[signal]") {
  const SignalPtr s = geometric_signal(0.5, 0.1);
  for (int k = 0; k <= 40; ++k) {
    INFO("k = " << k);
    CHECK(s->value(k * 0.1) == std::pow(0.5, k));
  }
  CHECK(geometric_signal(-3.0, 1.0, 2.0)->value(3.0) == -54.0);
  CHECK(breakpoints_of(*geometric_signal(1.0, 0.1), 1.0).size() == 1);  // 1^k: the start only
  CHECK_THROWS_AS(geometric_signal(0.5, 0.0), InputError);
  CHECK_THROWS_AS(alternating_signal(1.0, -1.0), InputError);
}

TEST_CASE("is_step: piecewise constant, no impulse, at most one jump after the window's start",
          "[signal]") {
  CHECK(is_step(*constant_signal(2.0), 0.0, 1.0));
  CHECK(is_step(*step_signal(1.0, 0.0), 0.0, 1.0));
  CHECK(is_step(*step_signal(1.0, 0.5, -1.0), 0.0, 1.0));
  // Two steps at one time are one jump; at two times, a staircase.
  CHECK(is_step(*sum_signal({step_signal(1.0, 0.5), step_signal(2.0, 0.5)}), 0.0, 1.0));
  const SignalPtr stairs = table_signal({0.0, 0.5, 0.5, 1.0, 1.0}, {1.0, 1.0, 2.0, 2.0, 3.0});
  CHECK_FALSE(is_step(*stairs, 0.0, 2.0));
  CHECK(is_step(*stairs, 0.0, 0.9));  // its window holds the first jump only
  CHECK(is_step(*stairs, 0.5, 2.0));  // the jump at the window's start is its step
  CHECK_FALSE(is_step(*table_signal({0.0, 1.0}, {0.0, 1.0}), 0.0, 1.0));  // a ramp
  CHECK_FALSE(is_step(*ramp_signal(1.0), 0.0, 1.0));
  CHECK(is_step(*ramp_signal(0.0, 0.0, 3.0), 0.0, 1.0));
  CHECK_FALSE(is_step(*sine_signal(1.0, 2.0), 0.0, 1.0));
  CHECK_FALSE(is_step(*impulse_signal(1.0, 0.2), 0.0, 1.0));
  CHECK(is_step(*impulse_signal(1.0, 0.2), 0.5, 1.0));  // before the window
  CHECK_FALSE(is_step(*alternating_signal(1.0, 0.1), 0.0, 1.0));
}
