// Scalar functions of time for set-points and disturbances. A signal is immutable after
// construction and evaluated on the integrator's hot path: value() allocates nothing
// and throws nothing. Breakpoints (jumps, kinks) are reported once, up front, so the
// simulator can stop the integrator there and re-initialise it after a jump.
#pragma once

#include <memory>
#include <optional>
#include <vector>

namespace cosim {

struct Breakpoint {
  double time_s;
  bool jumps;  // the value is discontinuous here (else only the slope is)
};

// A Dirac delta of `area` at time_s: not a value the integrator can evaluate but a jump
// of the state it drives (x += B * area). In a discrete-time run it is the Kronecker
// delta: `area` at the sample at time_s.
struct Impulse {
  double time_s;
  double area;  // [signal unit * s] in continuous time, [signal unit] in discrete time
};

class Signal {
 public:
  virtual ~Signal() = default;
  // Right-continuous: at a jump time, the value after the jump.
  virtual double value(double t_s) const = 0;
  // Appends the breakpoints in [0, horizon_s]; smooth signals append nothing.
  virtual void append_breakpoints(double horizon_s, std::vector<Breakpoint>& out) const;
  // Appends the impulses in [0, horizon_s]; value() is the signal without them.
  virtual void append_impulses(double horizon_s, std::vector<Impulse>& out) const;
  // The angular frequency [rad/s] when the signal is one sinusoid (the tracking metrics
  // need it), else nullopt.
  virtual std::optional<double> sinusoid_omega_rad_per_s() const { return std::nullopt; }
  // True when value() is constant between the breakpoints (which then all jump): a
  // constant, a step, a staircase, a sampled sequence, a sum of those.
  virtual bool is_piecewise_constant() const { return false; }
};

using SignalPtr = std::shared_ptr<const Signal>;

// A step over [from_s, to_s]: piecewise constant, without impulses there, with at most
// one jump after from_s (a constant is a step of zero). The step metrics (rise and
// settling times, overshoot, peak) are defined for a step set-point only.
bool is_step(const Signal& signal, double from_s, double to_s);

SignalPtr constant_signal(double value);
// initial_value before time_s, final_value from time_s on.
SignalPtr step_signal(double final_value, double time_s, double initial_value = 0.0);
// initial_value before start_s, initial_value + slope * (t - start_s) after.
SignalPtr ramp_signal(double slope_per_s, double start_s = 0.0, double initial_value = 0.0);
// offset + amplitude * sin(omega * t + phase).
SignalPtr sine_signal(double amplitude, double omega_rad_per_s, double phase_rad = 0.0,
                      double offset = 0.0);
SignalPtr sum_signal(std::vector<SignalPtr> terms);
// An impulse of `area` at time_s (value() is 0 everywhere).
SignalPtr impulse_signal(double area, double time_s = 0.0);
// Piecewise linear through (times_s[i], values[i]), constant outside the table. Times
// must be non-decreasing; a repeated time is a jump. Throws InputError otherwise.
SignalPtr table_signal(std::vector<double> times_s, std::vector<double> values);
// Sequences of a sample index k = sample_index(t, period_s), held constant over each
// period (jumps at every k * period_s) and 0 before t = 0: amplitude * (-1)^k and
// amplitude * ratio^k. At t = k * period_s they are exactly those values.
SignalPtr alternating_signal(double amplitude, double period_s);
SignalPtr geometric_signal(double ratio, double period_s, double amplitude = 1.0);

// floor(t / period_s), except that t within 1e-9 samples of a sample time is that sample
// (0.3 / 0.1 is 2.9999999999999996 in doubles, and t = 0.3 is sample 3).
long sample_index(double t_s, double period_s);

}  // namespace cosim
