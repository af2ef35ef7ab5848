// The antenna elevation plant of seed case 1 assembled from its components, for tests
// and benchmarks that drive the engine without a scenario file: converter (tau = 0.1 s) -> DC motor
// (R = 0.30 ohm, L = 0, k = 1.20 N m/A) -> rotor (J = 20 kg m^2, b = 240 N m s/rad).
#pragma once

#include <memory>

#include "cosim/engine/plant.hpp"
#include "cosim/models/converter.hpp"
#include "cosim/models/dc_motor.hpp"
#include "cosim/models/rotor.hpp"

namespace cosim {

inline void assemble_antenna_plant(Plant& plant) {
  plant.add(std::make_unique<Converter>("converter", ConverterParameters{0.1, {}, {}}));
  plant.add(std::make_unique<DcMotor>("motor", DcMotorParameters{0.30, 0.0, 1.20}));
  plant.add(std::make_unique<Rotor>("rotor", RotorParameters{20.0, 240.0}));
  plant.connect("converter.u", "motor.v");
  plant.connect("motor.torque", "rotor.torque");
  plant.connect("rotor.w", "motor.w");
  plant.connect_input("v", "converter.v");
  plant.connect_input("tau_load", "rotor.tau_load");
  plant.finalize();
}

}  // namespace cosim
