#include "cosim/models/rotor.hpp"

#include <cmath>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"
#include "cosim/models/nonlinear_blocks.hpp"

namespace cosim {

Rotor::Rotor(std::string name, const RotorParameters& p) : Component(std::move(name)), p_(p) {
  if (!(p.J_kg_m2 > 0.0)) throw InputError("rotor '" + this->name() + "': J must be > 0");
  if (!(p.b_Nm_s_per_rad >= 0.0)) throw InputError("rotor '" + this->name() + "': b must be >= 0");
  if (!(p.coulomb_Nm >= 0.0))
    throw InputError("rotor '" + this->name() + "': coulomb must be >= 0");
  if (!(p.static_Nm >= p.coulomb_Nm)) {
    throw InputError("rotor '" + this->name() + "': static must be >= coulomb");
  }
  if (!(p.theta_min_rad < p.theta_max_rad)) {
    throw InputError("rotor '" + this->name() + "': theta_min must be below theta_max");
  }
  if (!(p.restitution >= 0.0 && p.restitution <= 1.0)) {
    throw InputError("rotor '" + this->name() + "': restitution must be in [0, 1]");
  }
  if (!(p.rest_speed_rad_per_s > 0.0)) {
    throw InputError("rotor '" + this->name() + "': rest_speed must be > 0");
  }
}

void Rotor::outputs(double, std::span<const double> x, std::span<const double>,
                    std::span<double> y) const {
  y[0] = x[0];
  y[1] = x[1];
}

void Rotor::derivatives(double, std::span<const double> x, std::span<const double> u,
                        std::span<double> dxdt) const {
  if (motion_ == Motion::stuck || contact_ == Contact::at_min || contact_ == Contact::at_max) {
    dxdt[0] = 0.0;
    dxdt[1] = 0.0;
    return;
  }
  const double coulomb = motion_ == Motion::forward    ? p_.coulomb_Nm
                         : motion_ == Motion::backward ? -p_.coulomb_Nm
                                                       : 0.0;
  dxdt[0] = x[1];
  dxdt[1] = (u[0] - u[1] - p_.b_Nm_s_per_rad * x[1] - coulomb) / p_.J_kg_m2;
}

std::string Rotor::linearization_note() const {
  const bool friction = p_.coulomb_Nm > 0.0;
  if (!friction && !has_stops()) return {};
  return "rotor '" + name() + "': " +
         (friction && has_stops() ? "Coulomb friction and end stops"
          : friction              ? "Coulomb friction"
                                  : "end stops") +
         " ignored";
}

// Strictly between the stops: resting on one is not the linear model's motion.
bool Rotor::acts_linearly(std::span<const double> x, std::span<const double>) const {
  return p_.coulomb_Nm == 0.0 && x[0] > p_.theta_min_rad && x[0] < p_.theta_max_rad;
}

// Friction (first, with coulomb > 0): g0, the speed, while slipping (it comes to rest);
// g1, g2: the net torque against the static friction either way, while stuck (it breaks
// away). End stops (next, with a stop): while free, the distance to each stop, which
// falls through 0 at an impact; while resting on a stop, the net torque away from it
// beyond the static friction, which rises through 0 where it leaves. The functions of
// the other modes are held at 1, so that their crossings stop no step.
void Rotor::crossings(double, std::span<const double> x, std::span<const double> u,
                      std::span<double> g) const {
  const double net = u[0] - u[1];
  const bool at_min = contact_ == Contact::at_min, at_max = contact_ == Contact::at_max;
  if (friction_crossings() > 0) {
    const bool stuck = motion_ == Motion::stuck && !at_min && !at_max;
    g[0] = stuck || at_min || at_max ? 1.0 : x[1];
    g[1] = stuck ? net - p_.static_Nm : 1.0;
    g[2] = stuck ? net + p_.static_Nm : 1.0;
  }
  if (!has_stops()) return;
  const std::span<double> stops = g.subspan(friction_crossings(), kStopCrossings);
  const bool free = !at_min && !at_max;
  stops[0] = at_min                                    ? net - p_.static_Nm
             : free && std::isfinite(p_.theta_min_rad) ? x[0] - p_.theta_min_rad
                                                       : 1.0;
  stops[1] = at_max                                    ? -net - p_.static_Nm
             : free && std::isfinite(p_.theta_max_rad) ? p_.theta_max_rad - x[0]
                                                       : 1.0;
}

const char* Rotor::update_mode(double, std::span<double> x, std::span<const double> u,
                               std::span<const int> crossed) {
  const double net = u[0] - u[1];
  if (has_stops()) {
    const std::span<const int> stops = crossed.subspan(friction_crossings(), kStopCrossings);
    if (const char* what = update_contact(x, net, stops)) return what;
    if (contact_ != Contact::free) return nullptr;
  }
  if (friction_crossings() == 0) return nullptr;
  return update_motion(x, net, crossed.first(friction_crossings()));
}

// At an impact (a located crossing of a stop, or a stop reached at an event with the
// speed into it), or at the start on a stop.
const char* Rotor::update_contact(std::span<double> x, double net_Nm,
                                  std::span<const int> crossed) {
  const double theta = x[0], w = x[1];
  // Moving into the stop; at the start also at rest on it, pushed into it. (Later, at
  // rest on a stop while free is where it has just left it, the net torque within the
  // band of zero.)
  const bool start = contact_ == Contact::unknown;
  const auto into = [&](Contact stop) {
    const double w_away = stop == Contact::at_min ? w : -w;
    return w_away < 0.0 || (start && w_away == 0.0 && !pulls_away(stop, net_Nm, false));
  };
  switch (contact_) {
    case Contact::unknown:
      if (!(theta >= p_.theta_min_rad && theta <= p_.theta_max_rad)) {
        throw InputError("rotor '" + name() +
                         "': plant.initial_state theta = " + number_text(theta) +
                         " rad is outside the stops [" + number_text(p_.theta_min_rad) + ", " +
                         number_text(p_.theta_max_rad) + "] rad");
      }
      contact_ = Contact::free;
      [[fallthrough]];
    case Contact::free:
      if (crossed[0] < 0 || (theta <= p_.theta_min_rad && into(Contact::at_min))) {
        return reach_stop(x, net_Nm, Contact::at_min);
      }
      if (crossed[1] < 0 || (theta >= p_.theta_max_rad && into(Contact::at_max))) {
        return reach_stop(x, net_Nm, Contact::at_max);
      }
      return nullptr;
    case Contact::at_min:
      if (!pulls_away(Contact::at_min, net_Nm, crossed[0] > 0)) return nullptr;
      contact_ = Contact::free;
      motion_ = Motion::forward;
      return "left theta_min";
    case Contact::at_max:
      if (!pulls_away(Contact::at_max, net_Nm, crossed[1] > 0)) return nullptr;
      contact_ = Contact::free;
      motion_ = Motion::backward;
      return "left theta_max";
  }
  return nullptr;
}

// The speed reverses, scaled by the restitution; a rebound at or below rest_speed would
// start ever shorter flights that accumulate (Zeno), so the rotor rests on the stop
// instead, unless the net torque pulls it away at once.
const char* Rotor::reach_stop(std::span<double> x, double net_Nm, Contact stop) {
  const bool at_min = stop == Contact::at_min;
  x[0] = at_min ? p_.theta_min_rad : p_.theta_max_rad;
  const double rebound = -p_.restitution * x[1];
  if (std::abs(rebound) > p_.rest_speed_rad_per_s) {
    x[1] = rebound;
    contact_ = Contact::free;
    motion_ = rebound > 0.0 ? Motion::forward : Motion::backward;
    return at_min ? "bounced off theta_min" : "bounced off theta_max";
  }
  x[1] = 0.0;
  if (pulls_away(stop, net_Nm, false)) {
    contact_ = Contact::free;
    motion_ = at_min ? Motion::forward : Motion::backward;
    return at_min ? "stopped at theta_min" : "stopped at theta_max";
  }
  contact_ = stop;
  return at_min ? "resting at theta_min" : "resting at theta_max";
}

// The net torque away from the stop beyond the static friction (0 without friction):
// at a located crossing, or beyond the band at an event (it may have jumped there).
bool Rotor::pulls_away(Contact stop, double net_Nm, bool crossed) const {
  const double away_Nm = stop == Contact::at_min ? net_Nm : -net_Nm;
  const double band = kThresholdBand * (p_.static_Nm + std::abs(net_Nm));
  return crossed || away_Nm > p_.static_Nm + band;
}

// The speed is a state, so it changes sign only at a located crossing; the net torque
// may jump at any event (a held command), so sticking also breaks on its value.
const char* Rotor::update_motion(std::span<const double> x, double net,
                                 std::span<const int> crossed) {
  const double band = kThresholdBand * (p_.static_Nm + std::abs(net));
  const auto breakaway = [&] {
    if (crossed[1] > 0 || net > p_.static_Nm + band) return Motion::forward;
    if (crossed[2] < 0 || net < -p_.static_Nm - band) return Motion::backward;
    return Motion::stuck;
  };
  Motion next = motion_;
  switch (motion_) {
    case Motion::unknown:
      next = x[1] > 0.0 ? Motion::forward : x[1] < 0.0 ? Motion::backward : breakaway();
      break;
    case Motion::stuck:
      next = breakaway();
      break;
    case Motion::forward:
      if (crossed[0] < 0) next = net < -p_.static_Nm ? Motion::backward : Motion::stuck;
      break;
    case Motion::backward:
      if (crossed[0] > 0) next = net > p_.static_Nm ? Motion::forward : Motion::stuck;
      break;
  }
  if (next == motion_) return nullptr;
  motion_ = next;
  switch (motion_) {
    case Motion::forward:
      return "slipping forward";
    case Motion::backward:
      return "slipping backward";
    case Motion::stuck:
      return "stuck";
    case Motion::unknown:
      break;
  }
  return nullptr;
}

LinearBlock Rotor::linearization() const {
  const double J = p_.J_kg_m2;
  Eigen::MatrixXd A(2, 2);
  A << 0.0, 1.0, 0.0, -p_.b_Nm_s_per_rad / J;
  Eigen::MatrixXd B(2, 2);
  B << 0.0, 0.0, 1.0 / J, -1.0 / J;
  return {A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 2)};
}

nlohmann::json Rotor::parameters() const {
  nlohmann::json j{{"J", p_.J_kg_m2}, {"b", p_.b_Nm_s_per_rad}};
  if (p_.coulomb_Nm > 0.0) {
    j["coulomb"] = p_.coulomb_Nm;
    j["static"] = p_.static_Nm;
  }
  if (std::isfinite(p_.theta_min_rad)) j["theta_min"] = p_.theta_min_rad;
  if (std::isfinite(p_.theta_max_rad)) j["theta_max"] = p_.theta_max_rad;
  if (has_stops()) {
    j["restitution"] = p_.restitution;
    j["rest_speed"] = p_.rest_speed_rad_per_s;
  }
  return j;
}

std::unique_ptr<Component> make_rotor(ComponentContext& context) {
  ParameterMap& p = context.parameters;
  const double coulomb = p.number_or("coulomb", 0.0);
  RotorParameters r{.J_kg_m2 = p.positive_number("J"),
                    .b_Nm_s_per_rad = p.non_negative_number("b"),
                    .coulomb_Nm = coulomb,
                    .static_Nm = p.number_or("static", coulomb)};
  r.theta_min_rad = p.number_or("theta_min", r.theta_min_rad);
  r.theta_max_rad = p.number_or("theta_max", r.theta_max_rad);
  // What a stop does at an impact means nothing without a stop.
  const bool stops = p.has("theta_min") || p.has("theta_max");
  for (const char* key : {"restitution", "rest_speed"}) {
    if (!stops && p.has(key)) p.fail(key, "needs an end stop (theta_min or theta_max)");
  }
  r.restitution = p.number_or("restitution", r.restitution);
  r.rest_speed_rad_per_s = p.number_or("rest_speed", r.rest_speed_rad_per_s);
  return std::make_unique<Rotor>(context.name, r);
}

}  // namespace cosim
