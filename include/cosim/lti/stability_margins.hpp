// Gain and phase margins of a SISO loop transfer function L (negative feedback), continuous
// or discrete. Definitions:
//  - gain crossover: |L(jw)| = 1; phase margin PM = 180 + phase(L) there, wrapped to
//    (-180, 180] deg;
//  - phase crossover: phase(L) = -180 mod 360; gain margin GM = 1/|L| there (absolute), and
//    20 log10 GM in dB;
//  - with several crossovers the one closest to instability is reported: smallest |PM|,
//    smallest |GM in dB|; an empty optional means that crossover does not exist.
// The search scans a log grid (200 points per decade) and refines each sign change by
// bisection in log w to ~1e-14 relative. Default grid: continuous, 1e-3 times the smallest to
// 1e3 times the largest characteristic frequency (nonzero |poles|, |zeros|, and the
// crossovers of the low- and high-frequency asymptotes); discrete, from 1e-4 times the
// smallest characteristic frequency (mapped s = ln(z)/T) up to the Nyquist frequency pi/T,
// where a real negative L(-1) is a phase crossover.
#pragma once

#include <optional>
#include <vector>

#include "cosim/lti/transfer_function.hpp"

namespace cosim {

struct StabilityMargins {
  std::optional<double> gain_margin;            // absolute factor, 1/|L(w_pc)|
  std::optional<double> gain_margin_db;         // 20 log10(gain_margin)
  std::optional<double> phase_crossover_rad_s;  // where phase = -180 mod 360
  std::optional<double> phase_margin_deg;       // 180 + phase(L(w_gc)), in (-180, 180]
  std::optional<double> gain_crossover_rad_s;   // where |L| = 1
};

StabilityMargins stability_margins(const TransferFunction& loop);
// Same, scanning the given increasing grid of frequencies (rad/s) instead of the default.
StabilityMargins stability_margins(const TransferFunction& loop,
                                   const std::vector<double>& grid_rad_s);

}  // namespace cosim
