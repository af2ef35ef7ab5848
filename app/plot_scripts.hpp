// The gnuplot scripts of cosim's figures, written next to the data they draw so that a
// user can restyle a figure and re-render it with `gnuplot response.gp` in that folder.
// Each script renders its figures as PNG (pngcairo) and SVG, reads the data files by
// paths relative to the folder, and carries the few numbers it needs (bands, ranges)
// from the data as they were when it was written.
#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cosim {

struct FigureSize {
  int width;  // pixels, the same for the PNG and the SVG
  int height;
};

inline constexpr FigureSize kResponseFigure{1100, 750};
inline constexpr FigureSize kCompareMetricsFigure{1100, 500};

// compare.png/.svg overlays at most this many variants in one panel; more are split into
// groups of that many (small multiples), one below the other.
inline constexpr std::size_t kVariantsPerPanel = 8;
// The groups of `variants` variants, at least 1.
std::size_t compare_groups(std::size_t variants);
// 1200 wide; 60 px of title and 620 px per group.
FigureSize compare_figure_size(std::size_t variants);

// A spec of summary.json as `cosim run` prints it: "settling_time_5 <= 1.1",
// "time_in_band(band=0.5) <= 0.01".
std::string spec_text(const nlohmann::json& spec);

// DIR/response.gp, drawing response.png/.svg from DIR/trace.csv and DIR/summary.json.
// Returns the script's file name.
std::string write_response_script(const std::filesystem::path& dir);

// DIR/compare.gp, drawing compare.png/.svg (every variant's output and command) and
// compare_metrics.png/.svg from DIR/compare.csv, DIR/compare.json and the variants'
// trace.csv. Returns the script's file name.
std::string write_compare_script(const std::filesystem::path& dir);

// DIR/sweep.gp, drawing from DIR/sweep.csv and DIR/sweep.json sweep_histograms.png/.svg (a
// histogram of each spec's metric with its bound) and sweep_scatter.png/.svg (the two keys
// most rank-correlated with the metric of the spec most runs fail, each run a point coloured
// by its verdict). Returns the figures it draws: none without specs, no scatter without a
// numeric key. The script is DIR/sweep.gp.
std::vector<std::string> write_sweep_script(const std::filesystem::path& dir);

}  // namespace cosim
