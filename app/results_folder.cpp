#include "app/results_folder.hpp"

#include <string>
#include <vector>

#include "cosim/core/error.hpp"

namespace cosim {

namespace {

// A figure is its gnuplot script's drawing in two formats.
void add_figures(std::vector<std::string>& names, const std::vector<std::string>& figures) {
  for (const std::string& f : figures) {
    names.push_back(f + ".png");
    names.push_back(f + ".svg");
  }
}

std::vector<std::string> analyze_files() {
  std::vector<std::string> names{"bode.csv", "analysis.json", "pole_zero.csv", "root_locus.csv",
                                 "analyze.gp"};
  add_figures(names, {"pole_zero", "bode", "root_locus"});
  return names;
}

std::vector<std::string> files_of(ResultsOf command) {
  std::vector<std::string> names;
  switch (command) {
    case ResultsOf::run:
      names = analyze_files();  // --report draws the analyze figures too
      names.insert(names.end(),
                   {"trace.csv", "summary.json", "results.mat", "response.gp", "report.html"});
      add_figures(names, {"response"});
      break;
    case ResultsOf::compare:
      names = {"compare.csv", "compare.json", "compare.gp", "report.html"};
      add_figures(names, {"compare", "compare_metrics"});
      break;
    case ResultsOf::analyze:
      names = analyze_files();
      break;
    case ResultsOf::sweep:
      names = {"sweep.csv", "sweep.json", "sweep.partial.csv", "sweep.partial.json", "sweep.gp"};
      add_figures(names, {"sweep_histograms", "sweep_scatter"});
      break;
  }
  return names;
}

void remove_file(const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::remove(file, ec);
  if (ec) {
    throw InputError(file.string() + ": cannot remove the earlier run's file: " + ec.message());
  }
}

// A folder left empty goes too; one holding anything else cosim did not write stays.
void remove_if_empty(const std::filesystem::path& folder) {
  std::error_code ec;
  if (std::filesystem::is_directory(folder, ec) && std::filesystem::is_empty(folder, ec)) {
    remove_file(folder);
  }
}

// Each folder under `runs` (variants/, traces/) holds a run's files; only those are
// removed, so that such a folder that cosim did not make keeps what it holds.
void remove_run_folders(const std::filesystem::path& runs) {
  std::error_code ec;
  if (!std::filesystem::is_directory(runs, ec)) return;
  for (const auto& entry : std::filesystem::directory_iterator(runs)) {
    if (!entry.is_directory()) continue;
    for (const std::string& name : files_of(ResultsOf::run)) remove_file(entry.path() / name);
    remove_if_empty(entry.path());
  }
  remove_if_empty(runs);
}

// The Bode tables of a lifted loop's loops, bode_NAME.csv (analyze --bode), whose names
// depend on the scenario that wrote them.
void remove_loop_bode_tables(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;
  std::vector<std::filesystem::path> tables;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.starts_with("bode_") && name.ends_with(".csv")) {
      tables.push_back(entry.path());
    }
  }
  for (const std::filesystem::path& table : tables) remove_file(table);
}

}  // namespace

void remove_previous_results(const std::filesystem::path& dir, ResultsOf command) {
  for (const std::string& name : files_of(command)) remove_file(dir / name);
  if (command == ResultsOf::run || command == ResultsOf::analyze) remove_loop_bode_tables(dir);
  if (command == ResultsOf::compare) remove_run_folders(dir / "variants");
  if (command == ResultsOf::sweep) remove_run_folders(dir / "traces");
}

}  // namespace cosim
