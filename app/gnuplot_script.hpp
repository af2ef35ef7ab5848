// The pieces every cosim gnuplot script is written from: quoting, numbers, plot commands
// and the loop that renders one figure as PNG and SVG.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "app/plot_scripts.hpp"

namespace cosim {

inline constexpr const char* kPassColour = "#2ca02c";
inline constexpr const char* kFailColour = "#d62728";

// A gnuplot single-quoted string: only the quote itself is special, written twice.
std::string gnuplot_quoted(const std::string& text);
// A number placed in the script (a band edge, a range): the shortest exact form.
std::string exact_number(double v);
// A number shown to a reader (a legend entry): four significant digits.
std::string brief_number(double v);
// The plot elements of one plot command, joined with line continuations.
std::string plot_line(const std::vector<std::string>& elements);
// The figure's drawing commands run once per format, so the PNG and the SVG show the same
// thing and a restyled script changes both. Settings made before the loop hold for both.
void render_as_png_and_svg(std::ostream& gp, const std::string& figure, FigureSize size,
                           const std::string& drawing);
// True when object[key] exists and is a number.
bool has_number(const nlohmann::json& object, const char* key);

}  // namespace cosim
