// Rotating mass with viscous friction: J dw/dt + b w = torque - tau_load, dtheta/dt = w;
// with Coulomb friction, J dw/dt + b w + coulomb sign(w) = torque - tau_load while it
// slips, and it sticks (dw/dt = 0 at w = 0) while the net torque torque - tau_load stays
// within the static friction (Karnopp's model). The switches between slipping forward,
// sticking and slipping backward are events located by the integrator (docs/timing.md).
// With hard end stops theta_min <= theta <= theta_max, reaching a stop while moving into
// it is an event too: the speed reverses, w := -restitution w, or, when the rebound would
// be slower than rest_speed, the rotor rests on the stop (w = 0, dw/dt = 0) until the net
// torque pulls it away by more than the static friction.
#pragma once

#include <cmath>
#include <limits>

#include "cosim/engine/component.hpp"
#include "cosim/engine/component_registry.hpp"

namespace cosim {

struct RotorParameters {
  double J_kg_m2 = 0.0;         // inertia, > 0
  double b_Nm_s_per_rad = 0.0;  // viscous friction, >= 0
  double coulomb_Nm = 0.0;      // Coulomb (sliding) friction, >= 0
  double static_Nm = 0.0;       // static (break-away) friction, >= coulomb
  // Hard end stops (infinite: none), theta_min < theta_max.
  double theta_min_rad = -std::numeric_limits<double>::infinity();
  double theta_max_rad = std::numeric_limits<double>::infinity();
  double restitution = 0.0;            // in [0, 1]: rebound speed / impact speed; 0 plastic
  double rest_speed_rad_per_s = 1e-3;  // > 0: a slower rebound ends in rest at the stop
};

class Rotor final : public Component {
 public:
  Rotor(std::string name, const RotorParameters& p);

  // inputs: torque [N m] driving, tau_load [N m] load (opposing)
  // states and outputs: theta [rad], w [rad/s]
  std::vector<std::string> state_names() const override { return {"theta", "w"}; }
  std::vector<std::string> input_names() const override { return {"torque", "tau_load"}; }
  std::vector<std::string> output_names() const override { return {"theta", "w"}; }
  bool has_direct_feedthrough() const override { return false; }
  void outputs(double t_s, std::span<const double> x, std::span<const double> u,
               std::span<double> y) const override;
  void derivatives(double t_s, std::span<const double> x, std::span<const double> u,
                   std::span<double> dxdt) const override;
  LinearBlock linearization() const override;
  std::string linearization_note() const override;
  bool acts_linearly(std::span<const double> x, std::span<const double> u) const override;
  std::size_t crossing_count() const override {
    return friction_crossings() + (has_stops() ? kStopCrossings : 0);
  }
  void crossings(double t_s, std::span<const double> x, std::span<const double> u,
                 std::span<double> g) const override;
  const char* update_mode(double t_s, std::span<double> x, std::span<const double> u,
                          std::span<const int> crossed) override;
  nlohmann::json parameters() const override;

 private:
  enum class Motion { unknown, forward, stuck, backward };  // unknown: before the first event
  enum class Contact { unknown, free, at_min, at_max };     // at a stop: resting on it
  static constexpr std::size_t kStopCrossings = 2;          // one per stop
  std::size_t friction_crossings() const { return p_.coulomb_Nm > 0.0 ? 3 : 0; }
  bool has_stops() const {
    return std::isfinite(p_.theta_min_rad) || std::isfinite(p_.theta_max_rad);
  }
  const char* update_motion(std::span<const double> x, double net_Nm, std::span<const int> crossed);
  const char* update_contact(std::span<double> x, double net_Nm, std::span<const int> crossed);
  const char* reach_stop(std::span<double> x, double net_Nm, Contact stop);
  bool pulls_away(Contact stop, double net_Nm, bool crossed) const;
  RotorParameters p_;
  Motion motion_ = Motion::unknown;
  Contact contact_ = Contact::unknown;
};

// The factory of type "rotor": J [kg m^2], b [N m s/rad], optional coulomb and static [N m]
// (static defaults to coulomb), optional theta_min, theta_max [rad], restitution (0) and
// rest_speed [rad/s] (1e-3; restitution and rest_speed only with a stop).
std::unique_ptr<Component> make_rotor(ComponentContext& context);

}  // namespace cosim
