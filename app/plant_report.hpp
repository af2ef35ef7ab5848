// summary.json's "plant": what the run's output y and command u are, with their units, and
// the plant model as the scenario builds it (components, parameters with units,
// connections; a discrete plant's P(z)). The figures label their axes from it and the
// report shows it, both from the results folder alone (`cosim plot DIR`).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace cosim {

class ScenarioRun;

nlohmann::json plant_report(const ScenarioRun& run);

// A plant_report (or null, for a folder written before it existed): the unit of y
// ("output") or of u ("command"), empty when it is not known.
std::string plant_unit(const nlohmann::json& plant, const char* role);

// An axis label: "output y = rotor.theta [rad]", "command u = v [V]"; "(unit not given)"
// when the unit is not known, the symbol alone for a null plant.
std::string signal_label(const nlohmann::json& plant, const char* role, const char* symbol);

}  // namespace cosim
