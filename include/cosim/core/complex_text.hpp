// Complex numbers as a control engineer writes them in a scenario: "0.8", "0.8+0.2j",
// "0.8 - 0.2j", "-3j", "2e-3+1e-2i" (j or i for the imaginary unit).
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <string_view>

namespace cosim {

// The number `text` spells, or nullopt when it is not exactly one real or complex number
// (both parts finite).
std::optional<std::complex<double>> parse_complex(std::string_view text);

// The shortest text that parse_complex reads back as `value`: "0.5", "-1+2j", "-3j".
std::string complex_text(std::complex<double> value);

}  // namespace cosim
