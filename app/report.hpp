// report.html: one self-contained page of a results folder for a browser, with no server
// and nothing fetched (no external CSS, scripts, fonts or images): the scenario's name and
// description, the spec verdicts, the metrics, the controller's design and the figures
// gnuplot drew, their SVG text inlined. Every string from the scenario is HTML-escaped.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

namespace cosim {

struct RunRequest;
class ScenarioRun;

// Escapes & < > " ' for text and attribute values.
std::string html_escaped(const std::string& text);

// DIR/report.html from DIR/summary.json and whichever of response, pole_zero, bode and
// root_locus (.svg) DIR holds.
void write_run_report(const std::filesystem::path& dir, const std::string& description,
                      std::ostream& out);

// DIR/report.html from DIR/compare.json and DIR/compare.svg, compare_metrics.svg.
void write_compare_report(const std::filesystem::path& dir, const std::string& description,
                          std::ostream& out);

// `cosim run --report`: the response figure, the analyze figures (pole-zero map, Bode
// diagram, root locus) when the loop has a loop gain, then report.html, all in DIR.
void report_run(const RunRequest& request, const ScenarioRun& run, const std::filesystem::path& dir,
                std::ostream& out);

// `cosim compare --report`: the compare figures, then report.html, in DIR.
void report_compare(const std::filesystem::path& dir, const std::string& description,
                    std::ostream& out);

}  // namespace cosim
