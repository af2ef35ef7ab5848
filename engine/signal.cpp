#include "cosim/engine/signal.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

void Signal::append_breakpoints(double /*horizon_s*/, std::vector<Breakpoint>& /*out*/) const {}
void Signal::append_impulses(double /*horizon_s*/, std::vector<Impulse>& /*out*/) const {}

namespace {

bool within_horizon(double t_s, double horizon_s) { return t_s >= 0.0 && t_s <= horizon_s; }

void require_finite(double x, const char* what) {
  if (!std::isfinite(x)) {
    throw InputError(std::string("signal: ") + what + " must be finite, got " + number_text(x));
  }
}

class ConstantSignal final : public Signal {
 public:
  explicit ConstantSignal(double value) : value_(value) {}
  double value(double /*t_s*/) const override { return value_; }
  bool is_piecewise_constant() const override { return true; }

 private:
  double value_;
};

class StepSignal final : public Signal {
 public:
  StepSignal(double final_value, double time_s, double initial_value)
      : final_(final_value), time_s_(time_s), initial_(initial_value) {}
  double value(double t_s) const override { return t_s < time_s_ ? initial_ : final_; }
  void append_breakpoints(double horizon_s, std::vector<Breakpoint>& out) const override {
    // A step to the value it already has is a constant: nothing for the integrator to stop at.
    if (initial_ != final_ && within_horizon(time_s_, horizon_s)) out.push_back({time_s_, true});
  }
  bool is_piecewise_constant() const override { return true; }

 private:
  double final_;
  double time_s_;
  double initial_;
};

class RampSignal final : public Signal {
 public:
  RampSignal(double slope_per_s, double start_s, double initial_value)
      : slope_per_s_(slope_per_s), start_s_(start_s), initial_(initial_value) {}
  double value(double t_s) const override {
    return t_s < start_s_ ? initial_ : initial_ + slope_per_s_ * (t_s - start_s_);
  }
  void append_breakpoints(double horizon_s, std::vector<Breakpoint>& out) const override {
    if (slope_per_s_ != 0.0 && within_horizon(start_s_, horizon_s)) {
      out.push_back({start_s_, false});
    }
  }
  bool is_piecewise_constant() const override { return slope_per_s_ == 0.0; }

 private:
  double slope_per_s_;
  double start_s_;
  double initial_;
};

class SineSignal final : public Signal {
 public:
  SineSignal(double amplitude, double omega_rad_per_s, double phase_rad, double offset)
      : amplitude_(amplitude),
        omega_rad_per_s_(omega_rad_per_s),
        phase_rad_(phase_rad),
        offset_(offset) {}
  double value(double t_s) const override {
    return offset_ + amplitude_ * std::sin(omega_rad_per_s_ * t_s + phase_rad_);
  }
  std::optional<double> sinusoid_omega_rad_per_s() const override {
    if (amplitude_ == 0.0 || omega_rad_per_s_ == 0.0) return std::nullopt;
    return std::abs(omega_rad_per_s_);
  }
  bool is_piecewise_constant() const override {
    return amplitude_ == 0.0 || omega_rad_per_s_ == 0.0;
  }

 private:
  double amplitude_;
  double omega_rad_per_s_;
  double phase_rad_;
  double offset_;
};

class ImpulseSignal final : public Signal {
 public:
  ImpulseSignal(double area, double time_s) : area_(area), time_s_(time_s) {}
  double value(double /*t_s*/) const override { return 0.0; }
  bool is_piecewise_constant() const override { return true; }
  void append_impulses(double horizon_s, std::vector<Impulse>& out) const override {
    if (area_ != 0.0 && within_horizon(time_s_, horizon_s)) out.push_back({time_s_, area_});
  }

 private:
  double area_;
  double time_s_;
};

class SumSignal final : public Signal {
 public:
  explicit SumSignal(std::vector<SignalPtr> terms) : terms_(std::move(terms)) {}
  double value(double t_s) const override {
    double total = 0.0;
    for (const SignalPtr& term : terms_) total += term->value(t_s);
    return total;
  }
  void append_breakpoints(double horizon_s, std::vector<Breakpoint>& out) const override {
    for (const SignalPtr& term : terms_) term->append_breakpoints(horizon_s, out);
  }
  void append_impulses(double horizon_s, std::vector<Impulse>& out) const override {
    for (const SignalPtr& term : terms_) term->append_impulses(horizon_s, out);
  }
  bool is_piecewise_constant() const override {
    return std::all_of(terms_.begin(), terms_.end(),
                       [](const SignalPtr& term) { return term->is_piecewise_constant(); });
  }

 private:
  std::vector<SignalPtr> terms_;
};

class TableSignal final : public Signal {
 public:
  TableSignal(std::vector<double> times_s, std::vector<double> values)
      : times_s_(std::move(times_s)), values_(std::move(values)) {}

  double value(double t_s) const override {
    // First point strictly after t: at a repeated time this skips every copy, so the
    // segment starts at the last one and the value is the one after the jump.
    const auto after = std::upper_bound(times_s_.begin(), times_s_.end(), t_s);
    if (after == times_s_.begin()) return values_.front();
    if (after == times_s_.end()) return values_.back();
    const std::size_t i = static_cast<std::size_t>(after - times_s_.begin());
    const double fraction = (t_s - times_s_[i - 1]) / (times_s_[i] - times_s_[i - 1]);
    return values_[i - 1] + fraction * (values_[i] - values_[i - 1]);
  }

  // Every table time where the value jumps or the slope changes; the constant extension
  // before the first and after the last point makes the end points kinks too.
  void append_breakpoints(double horizon_s, std::vector<Breakpoint>& out) const override {
    const std::size_t n = times_s_.size();
    std::size_t first = 0;
    while (first < n) {
      std::size_t last = first;  // [first, last] share one time
      while (last + 1 < n && times_s_[last + 1] == times_s_[first]) ++last;
      if (within_horizon(times_s_[first], horizon_s)) {
        const bool jumps = values_[first] != values_[last];
        const double slope_before = first > 0 ? segment_slope(first - 1) : 0.0;
        const double slope_after = last + 1 < n ? segment_slope(last) : 0.0;
        if (jumps || slope_before != slope_after) out.push_back({times_s_[first], jumps});
      }
      first = last + 1;
    }
  }
  bool is_piecewise_constant() const override {
    for (std::size_t i = 0; i + 1 < times_s_.size(); ++i) {
      if (times_s_[i + 1] != times_s_[i] && values_[i + 1] != values_[i]) return false;
    }
    return true;
  }

 private:
  // Slope of the segment from point i to point i + 1 (their times differ).
  double segment_slope(std::size_t i) const {
    return (values_[i + 1] - values_[i]) / (times_s_[i + 1] - times_s_[i]);
  }

  std::vector<double> times_s_;
  std::vector<double> values_;
};

// The common part of the sampled sequences: their value at sample k, held over the period.
class SampledSequenceSignal : public Signal {
 public:
  SampledSequenceSignal(double amplitude, double period_s)
      : amplitude_(amplitude), period_s_(period_s) {}
  double value(double t_s) const final {
    const long k = sample_index(t_s, period_s_);
    return k < 0 ? 0.0 : amplitude_ * at(k);
  }
  void append_breakpoints(double horizon_s, std::vector<Breakpoint>& out) const final {
    if (amplitude_ == 0.0) return;
    const long last = sample_index(horizon_s, period_s_);  // 0.3 s at 0.1 s is sample 3
    for (long k = 0; k <= last; ++k) {
      // k T may exceed the horizon by rounding when k is the horizon's sample.
      if (at(k) != (k == 0 ? 0.0 : at(k - 1)))
        out.push_back({std::min(static_cast<double>(k) * period_s_, horizon_s), true});
    }
  }
  bool is_piecewise_constant() const final { return true; }

 private:
  virtual double at(long k) const = 0;  // the sequence at sample k >= 0, amplitude 1
  double amplitude_;
  double period_s_;
};

class AlternatingSignal final : public SampledSequenceSignal {
 public:
  using SampledSequenceSignal::SampledSequenceSignal;

 private:
  double at(long k) const override { return k % 2 == 0 ? 1.0 : -1.0; }
};

class GeometricSignal final : public SampledSequenceSignal {
 public:
  GeometricSignal(double ratio, double period_s, double amplitude)
      : SampledSequenceSignal(amplitude, period_s), ratio_(ratio) {}

 private:
  double at(long k) const override { return std::pow(ratio_, static_cast<double>(k)); }
  double ratio_;
};

void require_period(double period_s, const char* what) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw InputError(std::string("signal: ") + what + " period must be > 0 and finite, got " +
                     time_text(period_s));
  }
}

}  // namespace

long sample_index(double t_s, double period_s) {
  const double samples = t_s / period_s;
  const double nearest = std::round(samples);
  if (std::abs(samples - nearest) <= 1e-9 * std::max(1.0, std::abs(nearest))) {
    return static_cast<long>(nearest);
  }
  return static_cast<long>(std::floor(samples));
}

SignalPtr alternating_signal(double amplitude, double period_s) {
  require_finite(amplitude, "alternating amplitude");
  require_period(period_s, "alternating");
  return std::make_shared<AlternatingSignal>(amplitude, period_s);
}

SignalPtr geometric_signal(double ratio, double period_s, double amplitude) {
  require_finite(ratio, "geometric ratio");
  require_finite(amplitude, "geometric amplitude");
  require_period(period_s, "geometric");
  return std::make_shared<GeometricSignal>(ratio, period_s, amplitude);
}

SignalPtr constant_signal(double value) {
  require_finite(value, "constant value");
  return std::make_shared<ConstantSignal>(value);
}

SignalPtr step_signal(double final_value, double time_s, double initial_value) {
  require_finite(final_value, "step final value");
  require_finite(time_s, "step time");
  require_finite(initial_value, "step initial value");
  return std::make_shared<StepSignal>(final_value, time_s, initial_value);
}

SignalPtr ramp_signal(double slope_per_s, double start_s, double initial_value) {
  require_finite(slope_per_s, "ramp slope");
  require_finite(start_s, "ramp start");
  require_finite(initial_value, "ramp initial value");
  return std::make_shared<RampSignal>(slope_per_s, start_s, initial_value);
}

SignalPtr sine_signal(double amplitude, double omega_rad_per_s, double phase_rad, double offset) {
  require_finite(amplitude, "sine amplitude");
  require_finite(omega_rad_per_s, "sine frequency");
  require_finite(phase_rad, "sine phase");
  require_finite(offset, "sine offset");
  return std::make_shared<SineSignal>(amplitude, omega_rad_per_s, phase_rad, offset);
}

SignalPtr impulse_signal(double area, double time_s) {
  require_finite(area, "impulse area");
  require_finite(time_s, "impulse time");
  return std::make_shared<ImpulseSignal>(area, time_s);
}

SignalPtr sum_signal(std::vector<SignalPtr> terms) {
  for (const SignalPtr& term : terms) {
    if (!term) throw InputError("signal: a sum term is missing (null)");
  }
  return std::make_shared<SumSignal>(std::move(terms));
}

SignalPtr table_signal(std::vector<double> times_s, std::vector<double> values) {
  if (times_s.empty()) throw InputError("signal table: no points");
  if (times_s.size() != values.size()) {
    throw InputError("signal table: " + std::to_string(times_s.size()) + " times but " +
                     std::to_string(values.size()) + " values");
  }
  for (std::size_t i = 0; i < times_s.size(); ++i) {
    const auto point = [&] { return "signal table point " + std::to_string(i); };
    if (!std::isfinite(times_s[i]) || !std::isfinite(values[i])) {
      throw InputError(point() + " is not finite: (" + time_text(times_s[i]) + " s, " +
                       number_text(values[i]) + ")");
    }
    if (i > 0 && times_s[i] < times_s[i - 1]) {
      throw InputError(point() + ": time " + time_text(times_s[i]) +
                       " s is before the previous point's " + time_text(times_s[i - 1]) +
                       " s (times must be non-decreasing)");
    }
  }
  return std::make_shared<TableSignal>(std::move(times_s), std::move(values));
}

bool is_step(const Signal& signal, double from_s, double to_s) {
  if (!signal.is_piecewise_constant()) return false;
  std::vector<Impulse> impulses;
  signal.append_impulses(to_s, impulses);
  if (std::any_of(impulses.begin(), impulses.end(),
                  [&](const Impulse& i) { return i.time_s >= from_s; })) {
    return false;
  }
  std::vector<Breakpoint> breakpoints;
  signal.append_breakpoints(to_s, breakpoints);
  std::vector<double> later_jumps;  // two terms may jump at one time
  for (const Breakpoint& b : breakpoints) {
    if (b.time_s > from_s) later_jumps.push_back(b.time_s);
  }
  std::sort(later_jumps.begin(), later_jumps.end());
  return std::unique(later_jumps.begin(), later_jumps.end()) - later_jumps.begin() <= 1;
}

}  // namespace cosim
