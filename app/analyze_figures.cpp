#include "app/analyze_figures.hpp"

#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "app/plot_command.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/atomic_file.hpp"
#include "cosim/lti/frequency_response.hpp"
#include "cosim/lti/root_locus.hpp"

namespace cosim {

namespace {

using nlohmann::json;

Eigen::VectorXd coefficients(const json& values) {
  const std::vector<double> v = values.get<std::vector<double>>();
  return Eigen::VectorXd::Map(v.data(), static_cast<Eigen::Index>(v.size()));
}

void roots_rows(std::ostream& csv, const char* kind, const json& roots) {
  for (std::size_t i = 0; i < roots.at("re").size(); ++i) {
    csv << kind << "," << roots["re"][i].get<double>() << "," << roots["im"][i].get<double>()
        << "\n";
  }
}

// kind,re,im: the loop gain's poles and zeros (the open loop), the closed loop's poles and,
// for a pole-placement design, the poles it asked for.
std::string pole_zero_csv(const json& analysis) {
  const json& L = analysis.at("loop_gain").at("transfer_function");
  std::ostringstream csv;
  csv << std::setprecision(17) << "kind,re,im\n";
  roots_rows(csv, "open_loop_pole", L.at("poles"));
  roots_rows(csv, "open_loop_zero", L.at("zeros"));
  if (!analysis.at("closed_loop").is_null()) {
    roots_rows(csv, "closed_loop_pole", analysis["closed_loop"]);
  }
  const json& controller = analysis.at("controller");
  if (controller.is_object() && controller.contains("design") &&
      controller["design"].contains("requested_poles")) {
    roots_rows(csv, "requested_pole", controller["design"]["requested_poles"]);
  }
  return csv.str();
}

// k,re,im: every closed-loop pole of 1 + k L = 0 at every gain factor.
std::string root_locus_csv(const json& analysis) {
  const json& L = analysis.at("loop_gain").at("transfer_function");
  const TransferFunction loop = make_transfer_function(
      coefficients(L.at("num")), coefficients(L.at("den")), L.at("period").get<double>());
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

void write_analyze_data(const json& analysis, const std::filesystem::path& dir) {
  if (analysis.at("loop_gain").is_null()) {
    throw InputError("analyze figures: the scenario's loop has no loop gain");
  }
  write_file_atomically(dir / "analysis.json", analysis.dump(2) + "\n");
  write_file_atomically(dir / "pole_zero.csv", pole_zero_csv(analysis));
  write_file_atomically(dir / "root_locus.csv", root_locus_csv(analysis));
}

void write_analyze_figures(const json& analysis, const std::filesystem::path& dir,
                           std::ostream& out) {
  write_analyze_data(analysis, dir);
  plot_analyze(dir, out);
}

}  // namespace cosim
