// The quantizer: y = q round(u / q), one mode per level.
#include <cmath>

#include "cosim/core/error.hpp"
#include "cosim/models/nonlinear_blocks.hpp"
#include "models/static_block.hpp"

namespace cosim {

namespace {

// On average the staircase follows its input: its model is unit gain, and it counts as a
// feedthrough like that model (an instantaneous quantizer in a loop is an algebraic loop),
// though outputs() reads the level, which the input moves at events only.
class Quantizer final : public StaticBlock {
 public:
  Quantizer(std::string name, double step) : StaticBlock(std::move(name), 1.0, true), step_(step) {}

  void outputs(double, std::span<const double>, std::span<const double>,
               std::span<double> y) const override {
    y[0] = level_ * step_;
  }
  std::string linearization_note() const override {
    return "quantizer '" + name() + "': the steps ignored (unit gain)";
  }

  std::size_t crossing_count() const override { return 2; }
  void crossings(double, std::span<const double>, std::span<const double> u,
                 std::span<double> g) const override {
    g[0] = u[0] - (level_ + 0.5) * step_;
    g[1] = u[0] - (level_ - 0.5) * step_;
  }
  const char* update_mode(double, std::span<double>, std::span<const double> u,
                          std::span<const int> crossed) override {
    const double band = kThresholdBand * (step_ + std::abs(u[0]));
    double next = level_;
    if (crossed[0] > 0) {
      next = level_ + 1.0;
    } else if (crossed[1] < 0) {
      next = level_ - 1.0;
    } else if (std::abs(u[0] - level_ * step_) > 0.5 * step_ + band) {
      next = std::round(u[0] / step_);
    }
    if (next == level_) return nullptr;
    level_ = next;
    return "level";
  }

  nlohmann::json parameters() const override { return {{"step", step_}}; }

 private:
  double step_;
  double level_ = 0.0;  // y / q, an integer; settled from the input at the run's first event
};

}  // namespace

std::unique_ptr<Component> make_quantizer(ComponentContext& context) {
  return std::make_unique<Quantizer>(context.name, context.parameters.positive_number("step"));
}

}  // namespace cosim
