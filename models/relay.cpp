// The relay with hysteresis: on where u rises through on_point, off where it falls
// through off_point.
#include <algorithm>
#include <cmath>

#include "cosim/core/error.hpp"
#include "cosim/models/nonlinear_blocks.hpp"
#include "models/static_block.hpp"

namespace cosim {

namespace {

struct RelayParameters {
  double on_point = 0.0, off_point = 0.0;
  double on_value = 1.0, off_value = -1.0;
};

// No linear region: its model holds the output at the value it has (zero gain), and the
// output is the mode's value, which the input moves at events only (no feedthrough).
class Relay final : public StaticBlock {
 public:
  Relay(std::string name, const RelayParameters& p)
      : StaticBlock(std::move(name), 0.0, false), p_(p) {
    if (!(p.off_point < p.on_point)) {
      throw InputError("relay '" + this->name() + "': off_point must be below on_point");
    }
    band_ = kThresholdBand *
            (p.on_point - p.off_point + std::max(std::abs(p.on_point), std::abs(p.off_point)));
  }

  void outputs(double, std::span<const double>, std::span<const double>,
               std::span<double> y) const override {
    y[0] = on_ ? p_.on_value : p_.off_value;
  }
  std::string linearization_note() const override {
    return "relay '" + name() + "': no linear model (zero gain taken)";
  }

  std::size_t crossing_count() const override { return 2; }
  // Only the switching point of the present mode; the other is held at 1.
  void crossings(double, std::span<const double>, std::span<const double> u,
                 std::span<double> g) const override {
    g[0] = on_ ? 1.0 : u[0] - p_.on_point;
    g[1] = on_ ? u[0] - p_.off_point : 1.0;
  }
  const char* update_mode(double, std::span<double>, std::span<const double> u,
                          std::span<const int> crossed) override {
    if (!on_ && (crossed[0] > 0 || u[0] > p_.on_point + band_)) {
      on_ = true;
      return "on";
    }
    if (on_ && (crossed[1] < 0 || u[0] < p_.off_point - band_)) {
      on_ = false;
      return "off";
    }
    return nullptr;
  }

  nlohmann::json parameters() const override {
    return {{"on_point", p_.on_point},
            {"off_point", p_.off_point},
            {"on_value", p_.on_value},
            {"off_value", p_.off_value}};
  }

 private:
  RelayParameters p_;
  double band_ = 0.0;
  bool on_ = false;
};

}  // namespace

std::unique_ptr<Component> make_relay(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  RelayParameters r;
  r.on_point = p.number("on_point");
  r.off_point = p.number("off_point");
  r.on_value = p.number_or("on_value", 1.0);
  r.off_value = p.number_or("off_value", -1.0);
  return std::make_unique<Relay>(context.name, r);
}

}  // namespace cosim
