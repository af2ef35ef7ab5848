// The files each command writes into its results folder (docs/output-files.md), and their
// removal before it writes again: a rerun without --plot must not leave the earlier
// run's figures and report beside its new trace, nor a compare with other values its
// old variant folders.
#pragma once

#include <filesystem>

namespace cosim {

enum class ResultsOf {
  run,      // trace.csv, summary.json, results.mat, response figure, report.html with the
            // analyze files it draws
  compare,  // compare.csv/json, the variants' folders, compare figures, report.html
  analyze,  // bode.csv, analysis.json, pole_zero.csv, root_locus.csv, its figures
  sweep,    // sweep.csv/json, the kept traces' folders
};

// Removes from `dir` every file that `command` writes under any of its options (for compare,
// the variants' files too, for sweep the kept traces', and their folders when that leaves
// them empty); the files of
// the other commands and any other file stay. Throws InputError naming a file that cannot
// be removed.
void remove_previous_results(const std::filesystem::path& dir, ResultsOf command);

}  // namespace cosim
