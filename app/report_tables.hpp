// The tables of report.html, from the JSON files of a results folder: the metrics with
// their units, the controller's design as a person reads it (transfer functions as ratios
// of polynomials, roots as complex numbers, gains beside their states), and the plant
// model (components, parameters with units, P(s) or P(z)). Every string is HTML-escaped.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

namespace cosim {

// A number as the report shows it: 6 significant digits; "none" for null.
std::string report_value(const nlohmann::json& v);

// metric | value | unit, one row per metric of summary.json's "metrics".
void metrics_table(std::ostream& html, const nlohmann::json& metrics, const std::string& y_unit,
                   const std::string& u_unit);

// The controller object of summary.json (or of a compare variant) as label | value | unit.
void design_table(std::ostream& html, const nlohmann::json& controller);

// summary.json's plant, and the linear model P(s) of analysis.json when there is one
// (`analysis` null otherwise).
void plant_tables(std::ostream& html, const nlohmann::json& plant, const nlohmann::json& analysis);

}  // namespace cosim
