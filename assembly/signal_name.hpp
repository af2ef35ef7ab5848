// A name the scenario file gives a signal of its own (a controller, a sensor): a word, so
// it can never be taken for a plant port ("component.output").
#pragma once

#include <algorithm>
#include <cctype>
#include <string_view>

namespace cosim {

// Non-empty, letters, digits and '_' only.
inline bool is_word(std::string_view name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_';
  });
}

}  // namespace cosim
