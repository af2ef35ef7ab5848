// Text for messages and reports: lists of names and numbers as people read them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cosim {

// "a, b, c" (or with another separator); "" for none.
std::string joined(const std::vector<std::string>& names, std::string_view separator = ", ");

// 6 significant digits; -0 prints as 0.
std::string number_text(double v);

}  // namespace cosim
