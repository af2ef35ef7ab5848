// sweep.csv (docs/output-files.md): one row per run in index order, numbers in the
// shortest text that reads back to the same double, so that reading the file back (for
// sweep-merge and --resume) gives exactly the rows that were written.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cosim/analysis/sweep.hpp"

namespace cosim {

// run,status,<swept keys>,<metrics>,<spec labels>,error
std::vector<std::string> sweep_csv_header(const SweepColumns& columns);

// rows: in the order to write (sweep_command sorts them by index).
std::string sweep_csv(const SweepColumns& columns, const std::vector<SweepRow>& rows);

// One row as its line of sweep.csv (without the line break), and back: how a row
// travels between MPI ranks too. `where` names the line in errors ("sweep.csv:12").
std::string sweep_csv_line(const SweepRow& row);
SweepRow parse_sweep_csv_line(const std::string& line, const SweepColumns& columns,
                              const std::string& where);

// The rows of a sweep.csv written for `columns`; throws InputError naming the file and
// line when its header is another sweep's or a row cannot be read.
std::vector<SweepRow> read_sweep_csv(const std::filesystem::path& file,
                                     const SweepColumns& columns);

}  // namespace cosim
