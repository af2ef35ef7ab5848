#include "app/gnuplot_script.hpp"

#include <array>
#include <charconv>
#include <iomanip>
#include <sstream>

namespace cosim {

std::string gnuplot_quoted(const std::string& text) {
  std::string q = "'";
  for (const char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string exact_number(double v) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), v).ptr;
  return {text.data(), end};
}

std::string brief_number(double v) {
  std::ostringstream text;
  text << std::setprecision(4) << v;
  return text.str();
}

std::string plot_line(const std::vector<std::string>& elements) {
  std::string command = "  plot ";
  for (std::size_t i = 0; i < elements.size(); ++i) {
    command += (i == 0 ? "" : ", \\\n       ") + elements[i];
  }
  return command + "\n";
}

void render_as_png_and_svg(std::ostream& gp, const std::string& figure, FigureSize size,
                           const std::string& drawing) {
  const std::string dims = "size " + std::to_string(size.width) + "," + std::to_string(size.height);
  gp << "do for [format in \"png svg\"] {\n"
     << "  if (format eq \"png\") {\n"
     << "    set terminal pngcairo " << dims << " noenhanced font \"sans,11\"\n"
     << "  } else {\n"
     << "    set terminal svg " << dims << " noenhanced font \"sans,11\" background \"white\"\n"
     << "  }\n"
     << "  set output " << gnuplot_quoted(figure + ".") << ".format\n"
     << drawing << "  unset output\n"
     << "}\n";
}

bool has_number(const nlohmann::json& object, const char* key) {
  return object.is_object() && object.contains(key) && object.at(key).is_number();
}

}  // namespace cosim
