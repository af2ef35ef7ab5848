// Saturation and dead zone: curves of three linear pieces with corners at lower and upper.
#include "cosim/core/error.hpp"
#include "cosim/models/nonlinear_blocks.hpp"
#include "models/corner_pieces.hpp"
#include "models/static_block.hpp"

namespace cosim {

namespace {

// The model is the piece of slope 1: inside the limits of a saturation (where it holds
// exactly), outside a dead zone (where the offset of the nearer end is dropped).
class CornerBlock final : public StaticBlock {
 public:
  enum class Kind { saturation, dead_zone };
  using Piece = CornerPieces::Piece;

  CornerBlock(std::string name, Kind kind, double lower, double upper)
      : StaticBlock(std::move(name), 1.0, true), kind_(kind), pieces_(lower, upper) {
    if (!(lower < upper)) {
      throw InputError(std::string(kind_name()) + " '" + this->name() +
                       "': lower must be below upper");
    }
  }

  void outputs(double, std::span<const double>, std::span<const double> u,
               std::span<double> y) const override {
    const bool saturates = kind_ == Kind::saturation;
    switch (pieces_.piece()) {
      case Piece::below:
        y[0] = saturates ? pieces_.lower() : u[0] - pieces_.lower();
        break;
      case Piece::inside:
        y[0] = saturates ? u[0] : 0.0;
        break;
      case Piece::above:
        y[0] = saturates ? pieces_.upper() : u[0] - pieces_.upper();
        break;
    }
  }
  std::string linearization_note() const override {
    return std::string(kind_name()) + " '" + name() +
           "': " + (kind_ == Kind::saturation ? "the limits ignored" : "the zone ignored");
  }
  bool acts_linearly(std::span<const double>, std::span<const double> u) const override {
    return kind_ == Kind::saturation && pieces_.inside(u[0]);
  }

  std::size_t crossing_count() const override { return 2; }
  void crossings(double, std::span<const double>, std::span<const double> u,
                 std::span<double> g) const override {
    pieces_.crossings(u[0], g);
  }
  const char* update_mode(double, std::span<double>, std::span<const double> u,
                          std::span<const int> crossed) override {
    if (!pieces_.update(u[0], crossed)) return nullptr;
    switch (pieces_.piece()) {
      case Piece::below:
        return "below lower";
      case Piece::inside:
        return "between lower and upper";
      case Piece::above:
        return "above upper";
    }
    return nullptr;
  }

  nlohmann::json parameters() const override {
    return {{"lower", pieces_.lower()}, {"upper", pieces_.upper()}};
  }

 private:
  const char* kind_name() const { return kind_ == Kind::saturation ? "saturation" : "dead zone"; }

  Kind kind_;
  CornerPieces pieces_;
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
