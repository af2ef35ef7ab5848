// Checks of the figures and files cosim writes, shared by the plot, analyze-figure and
// report tests: a PNG's size and that it is not blank, the plot elements of gnuplot's SVG,
// the data rows of a CSV file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "app/plot_scripts.hpp"
#include "tests/temp_dir.hpp"  // read_text

namespace cosim::test {

// Lines after the header.
std::size_t data_rows(const std::filesystem::path& csv);

// Width and height from the PNG's IHDR chunk (REQUIREs a PNG).
FigureSize png_size(const std::filesystem::path& png);

// The PNG exists, has the expected size, and is more than 4 times the bytes of an empty
// page of that size rendered by gnuplot's pngcairo: curves, axes and text compress to a
// much larger file than a blank page.
void check_png(const std::filesystem::path& png, FigureSize expected);

// gnuplot's SVG has one group per plot element, legend entries included.
std::size_t svg_plot_elements(const std::filesystem::path& svg);

}  // namespace cosim::test
