#include "app/analyze_figures.hpp"

#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "app/analysis_json.hpp"
#include "app/analyze_views.hpp"
#include "app/plot_command.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/atomic_file.hpp"
#include "cosim/lti/frequency_response.hpp"
#include "cosim/lti/root_locus.hpp"

namespace cosim {

namespace {

void roots_rows(std::ostream& csv, const char* kind, const Roots& roots) {
  for (const auto& r : roots) csv << kind << "," << r.real() << "," << r.imag() << "\n";
}

// The same from roots as analysis.json holds them ({re: [...], im: [...]}).
void roots_rows(std::ostream& csv, const char* kind, const nlohmann::json& roots) {
  for (std::size_t i = 0; i < roots.at("re").size(); ++i) {
    csv << kind << "," << roots["re"][i].get<double>() << "," << roots["im"][i].get<double>()
        << "\n";
  }
}

// kind,re,im: the loop gain's poles and zeros (the open loop), the closed loop's poles and,
// for a pole-placement design, the poles it asked for; the marks from the loop's view
// (analyze_views.hpp).
std::string pole_zero_csv(const TransferFunction& loop, const nlohmann::json& view) {
  const ZeroPoleGain L = to_zero_pole_gain(loop);
  std::ostringstream csv;
  csv << std::setprecision(17) << "kind,re,im\n";
  roots_rows(csv, "open_loop_pole", L.poles);
  roots_rows(csv, "open_loop_zero", L.zeros);
  if (!view.at("closed_loop").is_null()) roots_rows(csv, "closed_loop_pole", view["closed_loop"]);
  // The design's requested poles are in its report only, as the scenario gave them.
  const nlohmann::json& controller = view.at("controller");
  if (controller.is_object() && controller.contains("design") &&
      controller["design"].contains("requested_poles")) {
    roots_rows(csv, "requested_pole", controller["design"]["requested_poles"]);
  }
  return csv.str();
}

// k,re,im: every closed-loop pole of 1 + k L = 0 at every gain factor.
std::string root_locus_csv(const TransferFunction& loop) {
  const std::vector<double> gains = root_locus_gains();
  const std::vector<Roots> locus = root_locus(loop, gains);
  std::ostringstream csv;
  csv << std::setprecision(17) << "k,re,im\n";
  for (std::size_t i = 0; i < gains.size(); ++i) {
    for (const auto& p : locus[i]) csv << gains[i] << "," << p.real() << "," << p.imag() << "\n";
  }
  return csv.str();
}

}  // namespace

std::vector<double> root_locus_gains() {
  std::vector<double> gains = logspace(-3.0, 3.0, 601);
  // The middle of the grid is 10^0 up to rounding; the design point is exactly 1.
  gains[300] = 1.0;
  return gains;
}

void write_analyze_data(const LoopAnalysis& analysis, const std::filesystem::path& dir) {
  const nlohmann::json json = analysis_json(analysis);
  const std::vector<FigureLoop> loops = figure_loops(json);
  // Their gains, in the same order: the scenario's loop's, or each lifted loop's that has one.
  std::vector<const TransferFunction*> gains;
  if (analysis.cascade_loops.empty() && analysis.loop_gain) {
    gains.push_back(&analysis.loop_gain->gain.L);
  }
  for (const CascadeLoopAnalysis& loop : analysis.cascade_loops) {
    if (loop.loop_gain) gains.push_back(&loop.loop_gain->gain.L);
  }
  if (loops.empty()) {
    throw InputError("analyze figures: the scenario's loop has no loop gain");
  }
  write_file_atomically(dir / "analysis.json", json.dump(2) + "\n");
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const std::string& suffix = loops[i].suffix;
    write_file_atomically(dir / ("pole_zero" + suffix + ".csv"),
                          pole_zero_csv(*gains.at(i), loops[i].analysis));
    write_file_atomically(dir / ("root_locus" + suffix + ".csv"), root_locus_csv(*gains.at(i)));
  }
}

void write_analyze_figures(const LoopAnalysis& analysis, const std::filesystem::path& dir,
                           std::ostream& out) {
  write_analyze_data(analysis, dir);
  plot_analyze(dir, out);
}

}  // namespace cosim
