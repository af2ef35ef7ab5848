#include "app/metric_units.hpp"

#include <array>
#include <string_view>

namespace cosim {

namespace {

enum class Unit { seconds, percent, degrees, decibels, ratio, of_y, of_y_times_s, of_u };

struct MetricUnit {
  std::string_view metric;
  Unit unit;
};

constexpr std::array<MetricUnit, 18> kUnits{{{"rise_time", Unit::seconds},
                                             {"settling_time_5", Unit::seconds},
                                             {"settling_time_2", Unit::seconds},
                                             {"peak_time", Unit::seconds},
                                             {"time_in_band", Unit::seconds},
                                             {"overshoot_pct", Unit::percent},
                                             {"phase_lag_deg", Unit::degrees},
                                             {"phase_margin_min", Unit::degrees},
                                             {"loop_gain_min", Unit::decibels},
                                             {"loop_gain_max", Unit::decibels},
                                             {"amplitude_ratio", Unit::ratio},
                                             {"return_difference_min", Unit::ratio},
                                             {"peak", Unit::of_y},
                                             {"steady_state_error", Unit::of_y},
                                             {"disturbance_peak", Unit::of_y},
                                             {"noise_peak", Unit::of_y},
                                             {"iae", Unit::of_y_times_s},
                                             {"max_abs_u", Unit::of_u}}};

}  // namespace

std::string metric_unit(const std::string& name, const std::string& y_unit,
                        const std::string& u_unit) {
  const std::string_view metric = std::string_view(name).substr(0, name.find('('));
  const std::string y = y_unit.empty() ? "units of y" : y_unit;
  for (const MetricUnit& m : kUnits) {
    if (m.metric != metric) continue;
    switch (m.unit) {
      case Unit::seconds:
        return "s";
      case Unit::percent:
        return "%";
      case Unit::degrees:
        return "deg";
      case Unit::decibels:
        return "dB";
      case Unit::ratio:
        return "";
      case Unit::of_y:
        return y;
      case Unit::of_y_times_s:
        return y + " s";
      case Unit::of_u:
        return u_unit.empty() ? "units of u" : u_unit;
    }
  }
  return "";
}

}  // namespace cosim
