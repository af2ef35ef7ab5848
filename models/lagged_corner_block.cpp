// Rate limiter and backlash: blocks with memory, whose one state is their output y and
// whose rate is a corner curve of the gap e = u - y over a time constant Td,
//   rate limiter  dy/dt = clamp(e / Td, falling, rising)  (Modelica's SlewRateLimiter),
//   backlash      dy/dt = deadzone(e, width / 2) / Td,
// that is a saturation and a dead zone of e, with their corners as modes (CornerPieces).
#include "cosim/models/nonlinear_blocks.hpp"
#include "models/corner_pieces.hpp"

namespace cosim {

namespace {

// Td when the scenario gives none: Modelica's default, 1 ms, far below the controller
// periods and the plants' time constants of the scenarios, so the lag is a small part of
// the response, while CVODE's implicit steps take the stiffness of 1 / Td in their stride.
constexpr double kDefaultTd_s = 1.0e-3;

// The model both blocks share: one state y = the output, no feedthrough, the corners of
// e = u - y as modes. Its linear model is the lag y' = (u - y) / Td, 1 / (Td s + 1).
class LaggedCornerBlock : public Component {
 public:
  using Piece = CornerPieces::Piece;

  LaggedCornerBlock(std::string name, double lower, double upper, double Td_s, double y0)
      : Component(std::move(name)), pieces_(lower, upper), Td_s_(Td_s), y0_(y0) {}

  std::vector<std::string> state_names() const override { return {"y"}; }
  std::vector<std::string> input_names() const override { return {"u"}; }
  std::vector<std::string> output_names() const override { return {"y"}; }
  std::vector<double> initial_state() const override { return {y0_}; }
  bool has_direct_feedthrough() const override { return false; }

  void outputs(double, std::span<const double> x, std::span<const double>,
               std::span<double> y) const override {
    y[0] = x[0];
  }
  LinearBlock linearization() const override {
    return {Eigen::MatrixXd::Constant(1, 1, -1.0 / Td_s_),
            Eigen::MatrixXd::Constant(1, 1, 1.0 / Td_s_), Eigen::MatrixXd::Constant(1, 1, 1.0),
            Eigen::MatrixXd::Constant(1, 1, 0.0)};
  }

  std::size_t crossing_count() const override { return 2; }
  void crossings(double, std::span<const double> x, std::span<const double> u,
                 std::span<double> g) const override {
    pieces_.crossings(u[0] - x[0], g);
  }
  const char* update_mode(double, std::span<double> x, std::span<const double> u,
                          std::span<const int> crossed) override {
    return pieces_.update(u[0] - x[0], crossed) ? piece_name(pieces_.piece()) : nullptr;
  }

 protected:
  virtual const char* piece_name(Piece piece) const = 0;

  const CornerPieces& pieces() const { return pieces_; }
  double Td_s() const { return Td_s_; }
  double y0() const { return y0_; }

 private:
  CornerPieces pieces_;
  double Td_s_;
  double y0_;
};

// Within its limits it is exactly the lag of its model.
class RateLimiter final : public LaggedCornerBlock {
 public:
  // rising > 0, falling < 0 (units of u per s), checked by the factory at their keys.
  RateLimiter(std::string name, double rising, double falling, double Td_s, double y0)
      : LaggedCornerBlock(std::move(name), falling * Td_s, rising * Td_s, Td_s, y0),
        rising_(rising),
        falling_(falling) {}

  void derivatives(double, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override {
    switch (pieces().piece()) {
      case Piece::below:
        dxdt[0] = falling_;
        break;
      case Piece::inside:
        dxdt[0] = (u[0] - x[0]) / Td_s();
        break;
      case Piece::above:
        dxdt[0] = rising_;
        break;
    }
  }
  std::string linearization_note() const override {
    return "rate limiter '" + name() + "': the rate limits ignored (a lag of Td)";
  }
  bool acts_linearly(std::span<const double> x, std::span<const double> u) const override {
    return pieces().inside(u[0] - x[0]);
  }
  nlohmann::json parameters() const override {
    return {{"rising", rising_}, {"falling", falling_}, {"Td", Td_s()}, {"y0", y0()}};
  }

 private:
  const char* piece_name(Piece piece) const override {
    switch (piece) {
      case Piece::below:
        return "falling-limited";
      case Piece::inside:
        return "linear";
      case Piece::above:
        return "rising-limited";
    }
    return nullptr;
  }

  double rising_, falling_;
};

// Its model is the lag while pushed, the half width's offset dropped (as a dead zone's
// model drops its zone); it never acts exactly like it: pushed, y lags u - width / 2.
class Backlash final : public LaggedCornerBlock {
 public:
  Backlash(std::string name, double width, double Td_s, double y0)
      : LaggedCornerBlock(std::move(name), -0.5 * width, 0.5 * width, Td_s, y0) {}

  void derivatives(double, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override {
    const double e = u[0] - x[0];
    switch (pieces().piece()) {
      case Piece::below:
        dxdt[0] = (e - pieces().lower()) / Td_s();
        break;
      case Piece::inside:
        dxdt[0] = 0.0;
        break;
      case Piece::above:
        dxdt[0] = (e - pieces().upper()) / Td_s();
        break;
    }
  }
  std::string linearization_note() const override {
    return "backlash '" + name() + "': the gap ignored (a lag of Td)";
  }
  bool acts_linearly(std::span<const double>, std::span<const double>) const override {
    return false;
  }
  nlohmann::json parameters() const override {
    return {{"width", pieces().upper() - pieces().lower()}, {"Td", Td_s()}, {"y0", y0()}};
  }

 private:
  const char* piece_name(Piece piece) const override {
    switch (piece) {
      case Piece::below:
        return "pushed down";
      case Piece::inside:
        return "in the gap";
      case Piece::above:
        return "pushed up";
    }
    return nullptr;
  }
};

// Td, > 0, or its default when the key is absent.
double time_constant(ParameterMap& p) {
  p.allow("Td");
  return p.has("Td") ? p.positive_number("Td") : kDefaultTd_s;
}

}  // namespace

std::unique_ptr<Component> make_rate_limiter(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  const double rising = p.positive_number("rising");
  const double falling = p.number_or("falling", -rising);
  if (!(falling < 0.0)) {
    p.fail("falling", "must be < 0 (got " + p.node("falling").text() + ")");
  }
  const double Td_s = time_constant(p);
  return std::make_unique<RateLimiter>(context.name, rising, falling, Td_s, p.number_or("y0", 0.0));
}

std::unique_ptr<Component> make_backlash(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  const double width = p.non_negative_number("width");
  const double Td_s = time_constant(p);
  return std::make_unique<Backlash>(context.name, width, Td_s, p.number_or("y0", 0.0));
}

}  // namespace cosim
