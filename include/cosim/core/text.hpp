// Text for messages and reports: lists of names and numbers as people read them.
#pragma once

#include <complex>
#include <string>
#include <string_view>
#include <vector>

namespace cosim {

// "a, b, c" (or with another separator); "" for none.
std::string joined(const std::vector<std::string>& names, std::string_view separator = ", ");

// 6 significant digits; -0 prints as 0.
std::string number_text(double v);
// The shortest text that reads back as exactly v (std::to_chars): "0.1", "1e-05".
std::string exact_number_text(double v);
// A time in a message, with the 9 significant digits that tell apart two ticks of a
// run of 10^6 samples: "0.000123", "1.23456789".
std::string time_text(double t_s);
// "0.5", "0.5+0.2j", "-1-3j": each part with 6 significant digits.
std::string number_text(std::complex<double> c);

}  // namespace cosim
