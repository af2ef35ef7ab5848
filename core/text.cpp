#include "cosim/core/text.hpp"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace cosim {

std::string joined(const std::vector<std::string>& names, std::string_view separator) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += separator;
    out += n;
  }
  return out;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v + 0.0;  // + 0.0: -0 prints as 0
  return s.str();
}

std::string exact_number_text(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return {buffer, result.ptr};
}

std::string time_text(double t_s) {
  std::ostringstream s;
  s << std::setprecision(9) << t_s + 0.0;
  return s.str();
}

std::string number_text(std::complex<double> c) {
  if (c.imag() == 0.0) return number_text(c.real());
  return number_text(c.real()) + (c.imag() < 0.0 ? "-" : "+") + number_text(std::abs(c.imag())) +
         "j";
}

std::string count_text(double n) {
  if (std::abs(n) >= 1e15 || !std::isfinite(n)) return time_text(n);
  std::ostringstream s;
  s << std::fixed << std::setprecision(0) << n;
  return s.str();
}

std::optional<std::size_t> invalid_utf8_at(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    std::size_t length = 0;
    char32_t code = 0, least = 0;
    if (lead < 0x80) {
      ++i;
      continue;
    } else if ((lead & 0xE0) == 0xC0) {
      length = 2, code = lead & 0x1F, least = 0x80;
    } else if ((lead & 0xF0) == 0xE0) {
      length = 3, code = lead & 0x0F, least = 0x800;
    } else if ((lead & 0xF8) == 0xF0) {
      length = 4, code = lead & 0x07, least = 0x10000;
    } else {
      return i;  // a continuation byte without its lead, or 0xF8..0xFF
    }
    if (i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      if ((byte(i + k) & 0xC0) != 0x80) return i;
      code = (code << 6) | (byte(i + k) & 0x3F);
    }
    // Overlong forms, UTF-16 surrogates and code points past Unicode are not UTF-8.
    if (code < least || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) return i;
    i += length;
  }
  return std::nullopt;
}

}  // namespace cosim
