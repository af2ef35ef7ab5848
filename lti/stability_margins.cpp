#include "cosim/lti/stability_margins.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "cosim/core/error.hpp"
#include "cosim/lti/frequency_response.hpp"

namespace cosim {
namespace {

constexpr double kPointsPerDecade = 200.0;
// Bisection stops when the bracket is this narrow relative to w (or after 200 halvings).
constexpr double kRelativeWidth = 1e-14;
// A Nyquist phase this close (deg) to -180 mod 360 counts as a phase crossover there.
constexpr double kNyquistPhaseTolerance = 1e-9;

// Root of f in [lo, hi] with f(lo), f(hi) of opposite sign, bisecting in log w.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  const bool rising = f(lo) < 0.0;
  for (int i = 0; i < 200 && hi - lo > kRelativeWidth * hi; ++i) {
    const double mid = std::sqrt(lo * hi);
    if ((f(mid) < 0.0) == rising) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return std::sqrt(lo * hi);
}

// Frequencies where the loop's asymptotes or roots say something happens (rad/s, > 0).
std::vector<double> characteristic_frequencies(const ZeroPoleGain& zpk, double period_s) {
  std::vector<double> freqs;
  const auto add_roots = [&](const Roots& roots) {
    for (const auto r : roots) {
      const double w =
          period_s > 0.0 ? (r == 0.0 ? 0.0 : std::abs(std::log(r)) / period_s) : std::abs(r);
      if (w > 0.0 && std::isfinite(w)) freqs.push_back(w);
    }
  };
  add_roots(zpk.zeros);
  add_roots(zpk.poles);
  if (period_s > 0.0) return freqs;
  // High frequency |L| ~ |k| w^(m-n): crosses 1 at |k|^(1/(n-m)).
  const auto excess = static_cast<double>(zpk.poles.size()) - static_cast<double>(zpk.zeros.size());
  if (excess != 0.0) freqs.push_back(std::pow(std::abs(zpk.gain), 1.0 / excess));
  // Low frequency |L| ~ |G0| w^(-q), q = (poles - zeros) at the origin.
  double q = 0.0;
  std::complex<double> g0 = zpk.gain;
  for (const auto z : zpk.zeros) {
    if (z == 0.0) {
      q -= 1.0;
    } else {
      g0 *= -z;
    }
  }
  for (const auto p : zpk.poles) {
    if (p == 0.0) {
      q += 1.0;
    } else {
      g0 /= -p;
    }
  }
  if (q != 0.0 && std::abs(g0) > 0.0) freqs.push_back(std::pow(std::abs(g0), 1.0 / q));
  return freqs;
}

std::vector<double> default_grid(const FrequencyEvaluator& loop) {
  const double T = loop.transfer_function().period_s;
  std::vector<double> freqs = characteristic_frequencies(loop.zero_pole_gain(), T);
  double lo = 1.0;
  double hi = 1.0;
  if (!freqs.empty()) {
    lo = *std::min_element(freqs.begin(), freqs.end());
    hi = *std::max_element(freqs.begin(), freqs.end());
  }
  if (T > 0.0) {
    const double nyquist = std::numbers::pi / T;
    lo = std::min(lo, nyquist) * 1e-4;
    hi = nyquist;
  } else {
    lo *= 1e-3;
    hi *= 1e3;
  }
  const double decades = std::log10(hi / lo);
  const auto count = static_cast<std::size_t>(std::ceil(decades * kPointsPerDecade)) + 1;
  std::vector<double> grid = logspace(std::log10(lo), std::log10(hi), count);
  grid.back() = hi;  // exactly Nyquist for discrete loops
  return grid;
}

}  // namespace

StabilityMargins stability_margins(const TransferFunction& loop) {
  return stability_margins(loop, default_grid(FrequencyEvaluator(loop)));
}

StabilityMargins stability_margins(const TransferFunction& loop,
                                   const std::vector<double>& grid_rad_s) {
  if (grid_rad_s.size() < 2 || !std::is_sorted(grid_rad_s.begin(), grid_rad_s.end()) ||
      !(grid_rad_s.front() > 0.0)) {
    throw InputError(
        "stability margins: the frequency grid needs at least 2 increasing, "
        "positive frequencies");
  }
  const FrequencyEvaluator L(loop);
  const auto log_magnitude = [&](double w) { return std::log(std::abs(L.value(w))); };
  const auto phase = [&](double w) { return L.phase_deg(w); };

  StabilityMargins result;
  const auto consider_gain_crossover = [&](double w) {
    const double pm = std::remainder(180.0 + phase(w), 360.0);
    if (!result.phase_margin_deg || std::abs(pm) < std::abs(*result.phase_margin_deg)) {
      result.phase_margin_deg = pm == -180.0 ? 180.0 : pm;
      result.gain_crossover_rad_s = w;
    }
  };
  const auto consider_phase_crossover = [&](double w) {
    const double gm = 1.0 / std::abs(L.value(w));
    const double gm_db = 20.0 * std::log10(gm);
    if (!result.gain_margin_db || std::abs(gm_db) < std::abs(*result.gain_margin_db)) {
      result.gain_margin = gm;
      result.gain_margin_db = gm_db;
      result.phase_crossover_rad_s = w;
    }
  };

  double m_prev = log_magnitude(grid_rad_s[0]);
  double p_prev = phase(grid_rad_s[0]);
  for (std::size_t i = 1; i < grid_rad_s.size(); ++i) {
    const double w0 = grid_rad_s[i - 1];
    const double w1 = grid_rad_s[i];
    const double m = log_magnitude(w1);
    const double p = phase(w1);
    if ((m_prev < 0.0) != (m < 0.0)) consider_gain_crossover(bisect(log_magnitude, w0, w1));
    // Every level -180 + 360 k strictly between the two phases is crossed in between.
    const double k_lo = std::floor((std::min(p_prev, p) + 180.0) / 360.0) + 1.0;
    const double k_hi = std::ceil((std::max(p_prev, p) + 180.0) / 360.0) - 1.0;
    for (double k = k_lo; k <= k_hi; k += 1.0) {
      const double level = -180.0 + 360.0 * k;
      consider_phase_crossover(bisect([&](double w) { return phase(w) - level; }, w0, w1));
    }
    m_prev = m;
    p_prev = p;
  }
  // Discrete loops are real at z = -1: a negative L(-1) is a phase crossover at Nyquist.
  const double last = grid_rad_s.back();
  const TransferFunction& h = L.transfer_function();
  if (h.is_discrete() && std::abs(last * h.period_s - std::numbers::pi) < 1e-12 &&
      std::abs(std::remainder(phase(last) + 180.0, 360.0)) < kNyquistPhaseTolerance) {
    consider_phase_crossover(last);
  }
  return result;
}

}  // namespace cosim
