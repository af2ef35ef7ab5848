#include "cosim/core/complex_text.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "cosim/core/text.hpp"

namespace cosim {
namespace {

// The whole of `text` as one finite double ("+0.2" included, which from_chars refuses).
std::optional<double> parse_real(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || text.front() == '+') return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

std::optional<std::complex<double>> parse_complex(std::string_view text) {
  std::string compact;
  for (const char c : text) {
    if (c != ' ') compact += c;
  }
  std::string_view s = compact;
  if (s.empty()) return std::nullopt;
  if (s.back() != 'j' && s.back() != 'i') {
    const auto real = parse_real(s);
    return real ? std::optional(std::complex<double>(*real, 0.0)) : std::nullopt;
  }
  s.remove_suffix(1);
  // The imaginary part starts at the last sign that is neither leading nor an exponent's.
  std::size_t split = std::string_view::npos;
  for (std::size_t i = s.size(); i-- > 1;) {
    if ((s[i] == '+' || s[i] == '-') && s[i - 1] != 'e' && s[i - 1] != 'E') {
      split = i;
      break;
    }
  }
  const std::string_view real_text = split == std::string_view::npos ? "0" : s.substr(0, split);
  std::string_view imag_text = split == std::string_view::npos ? s : s.substr(split);
  // "j" alone, "+j", "-j": a unit imaginary part.
  const std::string unit = std::string(imag_text) + "1";
  if (imag_text.empty() || imag_text == "+" || imag_text == "-") imag_text = unit;
  const auto real = parse_real(real_text);
  const auto imag = parse_real(imag_text);
  if (!real || !imag) return std::nullopt;
  return std::complex<double>(*real, *imag);
}

std::string complex_text(std::complex<double> value) {
  if (value.imag() == 0.0) return exact_number_text(value.real());
  const std::string imag = exact_number_text(value.imag()) + "j";
  if (value.real() == 0.0) return imag;
  return exact_number_text(value.real()) + (value.imag() > 0.0 ? "+" : "") + imag;
}

}  // namespace cosim
