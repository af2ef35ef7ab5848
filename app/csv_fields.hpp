// Fields of the CSV files cosim writes and reads back (compare.csv, sweep.csv): a field
// holding a comma, a double quote or a line break is quoted, its quotes doubled (RFC 4180).
#pragma once

#include <string>
#include <vector>

namespace cosim {

std::string csv_field(const std::string& text);

// The fields of one line as csv_field wrote them; an unclosed quote
// throws InputError with `where` ("sweep.csv:12") in its message.
std::vector<std::string> csv_fields(const std::string& line, const std::string& where);

}  // namespace cosim
