#include "cosim/analysis/loop_bode.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cosim/analysis/frequency_specs.hpp"
#include "cosim/lti/frequency_response.hpp"
#include "cosim/lti/stability_margins.hpp"

namespace cosim {

namespace {

std::vector<double> bode_grid(const TransferFunction& L, const std::vector<SpecCheck>& specs) {
  constexpr double kPerDecade = 100.0;
  double first = -2.0, last = 3.0;
  if (L.is_discrete()) {
    last = std::log10(std::numbers::pi / L.period_s);
    first = last - 5.0;
  } else {
    const StabilityMargins m = stability_margins(L);
    std::vector<double> crossovers;
    for (const auto& w : {m.gain_crossover_rad_s, m.phase_crossover_rad_s}) {
      if (w) crossovers.push_back(std::log10(*w));
    }
    if (!crossovers.empty()) {
      first = std::floor(*std::min_element(crossovers.begin(), crossovers.end())) - 3.0;
      last = std::ceil(*std::max_element(crossovers.begin(), crossovers.end())) + 3.0;
    }
    for (const SpecCheck& s : specs) {
      for (const auto& end : {s.above_rad_s, s.below_rad_s}) {
        if (end && *end > 0.0) {
          first = std::min(first, std::floor(std::log10(*end)) - 1.0);
          last = std::max(last, std::ceil(std::log10(*end)) + 1.0);
        }
      }
    }
  }
  return logspace(first, last,
                  static_cast<std::size_t>(std::lround((last - first) * kPerDecade)) + 1);
}

}  // namespace

LoopBode loop_bode(const TransferFunction& L, const std::vector<SpecCheck>& specs) {
  FrequencyResponse r = frequency_response(L, bode_grid(L, specs));
  LoopBode bode{
      std::move(r.frequency_rad_s), std::move(r.magnitude_db), std::move(r.phase_deg), {}, {}};
  const auto has = [&](const char* metric) {
    return std::any_of(specs.begin(), specs.end(),
                       [&](const SpecCheck& s) { return s.metric == metric; });
  };
  const bool lower = has("loop_gain_min"), upper = has("loop_gain_max");
  for (const double w : bode.frequency_rad_s) {
    if (lower) bode.min_bound_db.push_back(loop_gain_bound_db(specs, true, w));
    if (upper) bode.max_bound_db.push_back(loop_gain_bound_db(specs, false, w));
  }
  return bode;
}

}  // namespace cosim
