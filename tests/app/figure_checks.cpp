#include "tests/app/figure_checks.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <fstream>
#include <iterator>

#include "app/plot_command.hpp"
#include "tests/temp_dir.hpp"

namespace cosim::test {

namespace {

// An empty page of that size, rendered by the same terminal.
std::uintmax_t blank_png_bytes(const std::filesystem::path& dir, FigureSize size) {
  std::ofstream(dir / "blank.gp") << "set terminal pngcairo size " << size.width << ","
                                  << size.height << "\nset output 'blank.png'\n"
                                  << "set multiplot\nunset multiplot\n";
  run_gnuplot(dir, "blank.gp");
  return std::filesystem::file_size(dir / "blank.png");
}

}  // namespace

std::size_t data_rows(const std::filesystem::path& csv) {
  const std::string text = read_text(csv);
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  return lines == 0 ? 0 : lines - 1;  // the header
}

// IHDR follows the 8-byte signature: length and type (8 bytes), then width and height as
// big-endian 32-bit numbers.
FigureSize png_size(const std::filesystem::path& png) {
  const std::string bytes = read_text(png);
  REQUIRE(bytes.size() > 24);
  REQUIRE(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  REQUIRE(bytes.compare(12, 4, "IHDR") == 0);
  const auto be32 = [&](std::size_t at) {
    int v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = v * 256 + static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

void check_png(const std::filesystem::path& png, FigureSize expected) {
  INFO(png.string());
  REQUIRE(std::filesystem::exists(png));
  const FigureSize size = png_size(png);
  CHECK(size.width == expected.width);
  CHECK(size.height == expected.height);
  const TempDir scratch;
  CHECK(std::filesystem::file_size(png) > 4 * blank_png_bytes(scratch.path(), expected));
}

std::size_t svg_plot_elements(const std::filesystem::path& svg) {
  const std::string text = read_text(svg);
  std::size_t count = 0;
  for (auto at = text.find("<g id=\"gnuplot_plot_"); at != std::string::npos;
       at = text.find("<g id=\"gnuplot_plot_", at + 1)) {
    ++count;
  }
  return count;
}

}  // namespace cosim::test
