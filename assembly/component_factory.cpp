#include "cosim/assembly/component_factory.hpp"

#include "cosim/core/error.hpp"
#include "cosim/models/converter.hpp"
#include "cosim/models/dc_motor.hpp"
#include "cosim/models/rotor.hpp"

namespace cosim {

namespace {

std::unique_ptr<Component> build(const std::string& name, const std::string& type,
                                 ParameterMap& p) {
  if (type == "converter") {
    return std::make_unique<Converter>(
        name, ConverterParameters{p.positive_number("tau"), p.optional_number("v_min"),
                                  p.optional_number("v_max")});
  }
  if (type == "dc_motor") {
    return std::make_unique<DcMotor>(
        name, DcMotorParameters{p.positive_number("R"), p.non_negative_number("L"),
                                p.positive_number("k")});
  }
  if (type == "rotor") {
    return std::make_unique<Rotor>(
        name, RotorParameters{p.positive_number("J"), p.non_negative_number("b")});
  }
  p.fail("type", "unknown component type '" + type + "' (known: converter, dc_motor, rotor)");
}

}  // namespace

std::unique_ptr<Component> make_component(ComponentSpec spec) {
  std::unique_ptr<Component> component;
  try {
    component = build(spec.name, spec.type, spec.parameters);
  } catch (const InputError& e) {
    const std::string what = e.what();
    // Model constructors check relations between parameters; say where they came from.
    if (what.rfind(spec.parameters.file(), 0) == 0) throw;
    spec.parameters.fail_here(what);
  }
  spec.parameters.reject_unknown_keys();
  return component;
}

}  // namespace cosim
