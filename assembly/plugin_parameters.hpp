// The parameters a plugin gets: its scenario mapping as JSON, without the keys the host
// reads itself (include/cosim/plugin.h: parameters_json).
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "cosim/core/parameter_map.hpp"

namespace cosim {

// p's mapping without `host_keys`: a scalar that reads as a finite number becomes a JSON
// number (the same double cosim would read), any other scalar a string, a list an array,
// a mapping an object, a null null. Marks every key of p as known: only the plugin knows
// its keys, so it refuses the ones it does not know.
nlohmann::json plugin_parameters(ParameterMap& p,
                                 std::initializer_list<std::string_view> host_keys);

// The parameters as the text the entry point gets; bytes that are not UTF-8 (which YAML
// should not hold) become U+FFFD rather than an exception.
std::string json_text(const nlohmann::json& parameters);

}  // namespace cosim
