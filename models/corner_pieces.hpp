// Which of the three pieces of a curve with corners at lower and upper a variable e is on
// (below, between, above), as the modes of the blocks built on such a curve: saturation
// and dead zone (e = u), rate limiter and backlash (e = u - y). It gives the crossing
// functions of the corners and moves between the pieces at located crossings and at the
// run's events (the threshold band of nonlinear_blocks.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include "cosim/models/nonlinear_blocks.hpp"

namespace cosim {

class CornerPieces {
 public:
  enum class Piece { below, inside, above };

  // lower <= upper (the caller checks and says why); lower == upper is a curve with one
  // corner, whose middle piece is never entered from outside it.
  CornerPieces(double lower, double upper)
      : lower_(lower),
        upper_(upper),
        band_(kThresholdBand * (upper - lower + std::max(std::abs(lower), std::abs(upper)))) {}

  double lower() const { return lower_; }
  double upper() const { return upper_; }
  Piece piece() const { return piece_; }
  bool inside(double e) const { return lower_ < e && e < upper_; }

  void crossings(double e, std::span<double> g) const {
    g[0] = e - lower_;
    g[1] = e - upper_;
  }
  // At a located crossing (crossed as in Component::update_mode) the piece its direction
  // leads to; at an event (none flagged) the piece e lies in by more than the band. True
  // when the piece changed.
  bool update(double e, std::span<const int> crossed) {
    Piece next = piece_;
    if (crossed[1] > 0) {  // outward first: with lower == upper both are flagged
      next = Piece::above;
    } else if (crossed[0] < 0) {
      next = Piece::below;
    } else if (crossed[0] > 0 || crossed[1] < 0) {
      next = Piece::inside;
    } else if (e < lower_ - band_) {
      next = Piece::below;
    } else if (e > upper_ + band_) {
      next = Piece::above;
    } else if (lower_ + band_ < e && e < upper_ - band_) {
      next = Piece::inside;
    }
    if (next == piece_) return false;
    piece_ = next;
    return true;
  }

 private:
  double lower_, upper_;
  double band_;
  Piece piece_ = Piece::inside;  // settled from e at the run's first event
};

}  // namespace cosim
