#include "cosim/analysis/frequency_specs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "cosim/core/text.hpp"
#include "cosim/lti/frequency_response.hpp"
#include "cosim/lti/stability_margins.hpp"

namespace cosim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPointsPerDecade = 1000.0;
constexpr double kOpenEndDecades = 3.0;

// Nonzero |poles| and |zeros| in rad/s (a z-plane root mapped by s = ln(z) / T).
std::vector<double> characteristic_frequencies(const TransferFunction& L) {
  std::vector<double> w;
  for (const Roots& roots : {poles(L), zeros(L)}) {
    for (const auto& r : roots) {
      if (L.is_discrete() && r == 0.0) continue;
      const double f = std::abs(L.is_discrete() ? std::log(r) / L.period_s : r);
      if (f > 0.0) w.push_back(f);
    }
  }
  return w;
}

FrequencySpecValue loop_gain_extreme(const SpecCheck& spec, const TransferFunction& L) {
  // An open end lies three decades beyond every pole and zero (and the given end), where
  // |L| follows its asymptote and cannot turn back.
  std::vector<double> w = characteristic_frequencies(L);
  for (const auto& end : {spec.above_rad_s, spec.below_rad_s}) {
    if (end) w.push_back(*end);
  }
  const auto [least, greatest] = std::minmax_element(w.begin(), w.end());
  double lo = spec.above_rad_s.value_or(*least * std::pow(10.0, -kOpenEndDecades));
  double hi = spec.below_rad_s.value_or(*greatest * std::pow(10.0, kOpenEndDecades));
  std::string note;
  if (L.is_discrete()) {
    const double nyquist = std::numbers::pi / L.period_s;
    if (lo >= nyquist) {
      return {kNaN, std::nullopt,
              "the range lies above the Nyquist frequency " + number_text(nyquist) + " rad/s"};
    }
    if (hi > nyquist || !spec.below_rad_s) {
      note = "evaluated up to the Nyquist frequency " + number_text(nyquist) + " rad/s";
      hi = nyquist;
    }
  }
  const auto count = static_cast<std::size_t>(
      std::max(2.0, std::ceil(std::log10(hi / lo) * kPointsPerDecade) + 1.0));
  const FrequencyResponse r =
      frequency_response(L, logspace(std::log10(lo), std::log10(hi), count));
  const bool least_wanted = spec.metric == "loop_gain_min";
  const auto worst = least_wanted ? std::min_element(r.magnitude_db.begin(), r.magnitude_db.end())
                                  : std::max_element(r.magnitude_db.begin(), r.magnitude_db.end());
  const auto i = static_cast<std::size_t>(worst - r.magnitude_db.begin());
  return {*worst, r.frequency_rad_s[i], note};
}

bool covers(const SpecCheck& spec, double w_rad_s) {
  return w_rad_s >= spec.above_rad_s.value_or(0.0) &&
         w_rad_s <= spec.below_rad_s.value_or(std::numeric_limits<double>::infinity());
}

}  // namespace

bool is_frequency_spec(const SpecCheck& spec) {
  const auto& names = frequency_metric_names();
  return std::find(names.begin(), names.end(), spec.metric) != names.end();
}

bool is_return_difference_spec(const SpecCheck& spec) {
  return spec.metric == "return_difference_min";
}

bool names_loop(const SpecCheck& spec) { return !spec.loop.empty() || !spec.command.empty(); }

bool spec_reads_loop(const SpecCheck& spec, const std::string& loop, const std::string& command) {
  return spec.loop == loop && spec.command == command;
}

FrequencySpecValue evaluate_frequency_spec(const SpecCheck& spec, const TransferFunction& L) {
  if (spec.metric != "phase_margin_min") return loop_gain_extreme(spec, L);
  const StabilityMargins m = stability_margins(L);
  if (!m.phase_margin_deg) return {kNaN, std::nullopt, "no gain crossover (|L| never 1)"};
  return {*m.phase_margin_deg, m.gain_crossover_rad_s, ""};
}

double loop_gain_bound_db(const std::vector<SpecCheck>& specs, bool lower, double w_rad_s) {
  double bound = kNaN;
  for (const SpecCheck& spec : specs) {
    if (spec.metric != (lower ? "loop_gain_min" : "loop_gain_max") || !covers(spec, w_rad_s))
      continue;
    if (std::isnan(bound)) {
      bound = spec.bound;
    } else {
      bound = lower ? std::max(bound, spec.bound) : std::min(bound, spec.bound);
    }
  }
  return bound;
}

}  // namespace cosim
