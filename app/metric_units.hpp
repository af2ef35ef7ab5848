// The unit of each metric of docs/metrics.md, for report.html's tables: times in s, the
// overshoot in %, angles in deg, loop gains in dB, the output's metrics in the unit of y
// and max_abs_u in the unit of u (summary.json's plant says what those are).
#pragma once

#include <string>

namespace cosim {

// name: a reported metric name or label ("settling_time_5", "time_in_band(band=0.5)").
// y_unit, u_unit: the plant's, or empty when not known ("units of y" is shown then). ""
// for a ratio (amplitude_ratio).
std::string metric_unit(const std::string& name, const std::string& y_unit,
                        const std::string& u_unit);

}  // namespace cosim
