// Text for messages and reports: lists of names and numbers as people read them.
#pragma once

#include <complex>
#include <cstddef>
#include <optional>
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
// A count of things, every digit of it up to 10^15 ("1000001", not "1e+06", where a
// limit of 1000000 is compared with it), beyond as time_text does: "1e+300".
std::string count_text(double n);

// Where `text` first breaks UTF-8 (a stray byte, a truncated or overlong sequence, a
// surrogate, a code point above U+10FFFF): its byte offset; nullopt for valid UTF-8.
std::optional<std::size_t> invalid_utf8_at(std::string_view text);

}  // namespace cosim
