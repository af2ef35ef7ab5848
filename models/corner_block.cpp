// Saturation and dead zone: curves of three linear pieces with corners at lower and upper.
#include <algorithm>
#include <cmath>

#include "cosim/core/error.hpp"
#include "cosim/models/nonlinear_blocks.hpp"
#include "models/static_block.hpp"

namespace cosim {

namespace {

// The model is the piece of slope 1: inside the limits of a saturation (where it holds
// exactly), outside a dead zone (where the offset of the nearer end is dropped).
class CornerBlock final : public StaticBlock {
 public:
  enum class Kind { saturation, dead_zone };

  CornerBlock(std::string name, Kind kind, double lower, double upper)
      : StaticBlock(std::move(name), 1.0, true), kind_(kind), lower_(lower), upper_(upper) {
    if (!(lower < upper)) {
      throw InputError(std::string(kind_name()) + " '" + this->name() +
                       "': lower must be below upper");
    }
    band_ = kThresholdBand * (upper - lower + std::max(std::abs(lower), std::abs(upper)));
  }

  void outputs(double, std::span<const double>, std::span<const double> u,
               std::span<double> y) const override {
    const bool saturates = kind_ == Kind::saturation;
    switch (piece_) {
      case Piece::below:
        y[0] = saturates ? lower_ : u[0] - lower_;
        break;
      case Piece::inside:
        y[0] = saturates ? u[0] : 0.0;
        break;
      case Piece::above:
        y[0] = saturates ? upper_ : u[0] - upper_;
        break;
    }
  }
  std::string linearization_note() const override {
    return std::string(kind_name()) + " '" + name() +
           "': " + (kind_ == Kind::saturation ? "the limits ignored" : "the zone ignored");
  }
  bool acts_linearly(std::span<const double>, std::span<const double> u) const override {
    return kind_ == Kind::saturation && lower_ < u[0] && u[0] < upper_;
  }

  std::size_t crossing_count() const override { return 2; }
  void crossings(double, std::span<const double>, std::span<const double> u,
                 std::span<double> g) const override {
    g[0] = u[0] - lower_;
    g[1] = u[0] - upper_;
  }
  const char* update_mode(double, std::span<double>, std::span<const double> u,
                          std::span<const int> crossed) override {
    Piece next = piece_;
    if (crossed[0] != 0) {
      next = crossed[0] < 0 ? Piece::below : Piece::inside;
    } else if (crossed[1] != 0) {
      next = crossed[1] > 0 ? Piece::above : Piece::inside;
    } else if (u[0] < lower_ - band_) {
      next = Piece::below;
    } else if (u[0] > upper_ + band_) {
      next = Piece::above;
    } else if (lower_ + band_ < u[0] && u[0] < upper_ - band_) {
      next = Piece::inside;
    }
    if (next == piece_) return nullptr;
    piece_ = next;
    switch (piece_) {
      case Piece::below:
        return "below lower";
      case Piece::inside:
        return "between lower and upper";
      case Piece::above:
        return "above upper";
    }
    return nullptr;
  }

  nlohmann::json parameters() const override { return {{"lower", lower_}, {"upper", upper_}}; }

 private:
  enum class Piece { below, inside, above };
  const char* kind_name() const { return kind_ == Kind::saturation ? "saturation" : "dead zone"; }

  Kind kind_;
  double lower_, upper_;
  double band_ = 0.0;
  Piece piece_ = Piece::inside;  // settled from the input at the run's first event
};

std::unique_ptr<Component> make_corner_block(ComponentContext& context, CornerBlock::Kind kind) {
  ParameterMap& p = context.parameters;
  const double lower = p.number("lower");
  const double upper = p.number("upper");
  return std::make_unique<CornerBlock>(context.name, kind, lower, upper);
}

}  // namespace

std::unique_ptr<Component> make_saturation(ComponentContext& context) {
  return make_corner_block(context, CornerBlock::Kind::saturation);
}

std::unique_ptr<Component> make_dead_zone(ComponentContext& context) {
  return make_corner_block(context, CornerBlock::Kind::dead_zone);
}

}  // namespace cosim
