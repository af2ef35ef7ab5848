#include "cosim/models/builtin_units.hpp"

#include <array>

namespace cosim {

namespace {

struct NamedUnit {
  const char* type;
  const char* name;
  const char* unit;
};

template <std::size_t N>
std::string unit_in(const std::array<NamedUnit, N>& table, const std::string& type,
                    const std::string& name) {
  for (const NamedUnit& u : table) {
    if (type == u.type && name == u.name) return u.unit;
  }
  return {};
}

// converter.hpp, dc_motor.hpp, rotor.hpp.
constexpr std::array<NamedUnit, 10> kPortUnits{{{"converter", "v", "V"},
                                                {"converter", "u", "V"},
                                                {"dc_motor", "v", "V"},
                                                {"dc_motor", "w", "rad/s"},
                                                {"dc_motor", "torque", "N m"},
                                                {"dc_motor", "i", "A"},
                                                {"rotor", "torque", "N m"},
                                                {"rotor", "tau_load", "N m"},
                                                {"rotor", "theta", "rad"},
                                                {"rotor", "w", "rad/s"}}};

constexpr std::array<NamedUnit, 8> kParameterUnits{{{"converter", "tau", "s"},
                                                    {"converter", "v_min", "V"},
                                                    {"converter", "v_max", "V"},
                                                    {"dc_motor", "R", "ohm"},
                                                    {"dc_motor", "L", "H"},
                                                    {"dc_motor", "k", "N m/A"},
                                                    {"rotor", "J", "kg m^2"},
                                                    {"rotor", "b", "N m s/rad"}}};

}  // namespace

std::string builtin_port_unit(const std::string& type, const std::string& port) {
  return unit_in(kPortUnits, type, port);
}

std::string builtin_parameter_unit(const std::string& type, const std::string& parameter) {
  return unit_in(kParameterUnits, type, parameter);
}

}  // namespace cosim
