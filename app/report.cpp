#include "app/report.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "app/analyze_command.hpp"
#include "app/analyze_views.hpp"
#include "app/commands.hpp"
#include "app/gnuplot_script.hpp"
#include "app/metric_units.hpp"
#include "app/plant_report.hpp"
#include "app/plot_command.hpp"
#include "app/plot_data.hpp"
#include "app/plot_scripts.hpp"
#include "app/report_tables.hpp"
#include "cosim/analysis/cascade_loop_gains.hpp"
#include "cosim/analysis/loop_gain.hpp"
#include "cosim/assembly/scenario_run.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {

namespace {

using nlohmann::json;

// Inline, so that the page needs nothing else. 60em (about 1000 px at the default font)
// fits a laptop's screen; the figures scale to that width (gnuplot's SVG has a viewBox).
const char* const kStyle =
    R"(body{font-family:sans-serif;margin:1.5em auto;max-width:60em;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1.5em}
th,td{border:1px solid #ccc;padding:0.25em 0.6em;text-align:left;vertical-align:top}
th{background:#f3f3f3;font-weight:normal}
tr:first-child th{font-weight:bold}
td.pass{color:#2ca02c;font-weight:bold}
td.fail{color:#d62728;font-weight:bold}
.wide{overflow-x:auto}
figure{margin:1em 0}
figure svg{width:100%;height:auto}
)";

// A value of a JSON file as the report shows it, escaped.
std::string value_html(const json& v) { return html_escaped(report_value(v)); }

std::string verdict_cell(const json& spec) {
  const bool pass = spec.at("pass").get<bool>();
  return std::string("<td class=\"") + (pass ? "pass\">PASS" : "fail\">FAIL") + "</td>";
}

void verdict_table(std::ostream& html, const json& specs, const std::string& y_unit,
                   const std::string& u_unit) {
  html << "<table class=\"verdicts\">\n<tr><th>spec</th><th>value</th><th>unit</th>"
          "<th>verdict</th></tr>\n";
  for (const json& spec : specs) {
    html << "<tr><td>" << html_escaped(spec_text(spec)) << "</td><td>"
         << value_html(spec.value("value", json())) << "</td><td>"
         << html_escaped(metric_unit(spec.at("metric").get<std::string>(), y_unit, u_unit))
         << "</td>" << verdict_cell(spec) << "</tr>\n";
  }
  html << "</table>\n";
}

// "settling_time_5 [s]": a column heading of the compare tables.
std::string heading_with_unit(const std::string& metric, const std::string& y_unit,
                              const std::string& u_unit) {
  const std::string unit = metric_unit(metric, y_unit, u_unit);
  return html_escaped(unit.empty() ? metric : metric + " [" + unit + "]");
}

// The SVG element gnuplot wrote, without the XML prolog that only a standalone file has.
std::string inline_svg(const std::filesystem::path& svg) {
  std::ifstream in(svg, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  const auto start = content.find("<svg");
  if (!in || start == std::string::npos) throw InputError(svg.string() + ": not an SVG file");
  return content.substr(start);
}

void figures(std::ostream& html, const std::filesystem::path& dir,
             const std::vector<std::pair<std::string, std::string>>& names) {
  html << "<h2>Figures</h2>\n";
  for (const auto& [name, caption] : names) {
    const std::filesystem::path svg = dir / (name + ".svg");
    if (!std::filesystem::exists(svg)) continue;
    // A lifted loop's figures carry its controller's name, from the scenario.
    html << "<figure id=\"" << html_escaped(name) << "\">\n"
         << inline_svg(svg) << "\n<figcaption>" << html_escaped(caption) << " ("
         << html_escaped(name) << ".svg, script next to it)</figcaption>\n</figure>\n";
  }
}

void page_start(std::ostream& html, const std::string& scenario, const std::string& description,
                const std::string& kind) {
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<title>cosim report: " << html_escaped(scenario) << "</title>\n<style>\n"
       << kStyle << "</style>\n</head>\n<body>\n<h1>" << html_escaped(scenario) << "</h1>\n"
       << "<p class=\"description\">" << html_escaped(description) << "</p>\n<p>" << kind
       << "</p>\n";
}

void save(const std::filesystem::path& dir, const std::ostringstream& html, std::ostream& out) {
  write_file_atomically(dir / "report.html", html.str() + "</body>\n</html>\n");
  out << "report      " << (dir / "report.html").string() << "\n";
}

}  // namespace

std::string html_escaped(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&#39;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

void write_run_report(const std::filesystem::path& dir, const std::string& description,
                      std::ostream& out) {
  const json summary = read_json_file(dir / "summary.json");
  std::ostringstream html;
  page_start(html, summary.at("scenario").get<std::string>(), description,
             "<code>cosim run</code>: one simulation of the scenario.");
  const json plant = summary.value("plant", json());
  const std::string y_unit = plant_unit(plant, "output"), u_unit = plant_unit(plant, "command");
  if (!summary.at("specs").empty()) {
    html << "<h2>Specs</h2>\n";
    verdict_table(html, summary.at("specs"), y_unit, u_unit);
  }
  html << "<h2>Metrics</h2>\n";
  metrics_table(html, summary.at("metrics"), y_unit, u_unit);
  html << "<h2>Design</h2>\n";
  design_table(html, summary.at("controller"));
  html << "<h2>Plant</h2>\n";
  const std::filesystem::path analysis_file = dir / "analysis.json";
  const json analysis =
      std::filesystem::exists(analysis_file) ? read_json_file(analysis_file) : json();
  plant_tables(html, plant, analysis);
  std::vector<std::pair<std::string, std::string>> shown{
      {"response", "Response: set-point, output, sampled measurement, held command"}};
  // The loop's figures, or each lifted loop's (analyze_views.hpp).
  for (const FigureLoop& loop :
       analysis.is_null() ? std::vector<FigureLoop>() : figure_loops(analysis)) {
    const std::string of = loop.suffix.empty() ? "the loop" : "loop " + loop.suffix.substr(1);
    const std::string gain = loop.suffix.empty() ? "the loop gain" : "the gain of " + of;
    shown.emplace_back("pole_zero" + loop.suffix,
                       "Poles and zeros of " + gain + ", closed-loop poles");
    shown.emplace_back("bode" + loop.suffix, "Bode diagram of " + gain);
    shown.emplace_back("root_locus" + loop.suffix, "Root locus of " + of + " over a gain factor");
  }
  figures(html, dir, shown);
  save(dir, html, out);
}

void write_compare_report(const std::filesystem::path& dir, const std::string& description,
                          std::ostream& out) {
  const json compare = read_json_file(dir / "compare.json");
  const json& variants = compare.at("variants");
  std::ostringstream html;
  page_start(html, compare.at("scenario").get<std::string>(), description,
             "<code>cosim compare</code>: " + std::to_string(variants.size()) +
                 " variants of the scenario.");
  // Every variant runs the same plant: its units and model are the first variant's.
  json plant;
  for (const json& v : variants) {
    const std::filesystem::path summary = dir / v.at("folder").get<std::string>() / "summary.json";
    if (!std::filesystem::exists(summary)) continue;
    plant = read_json_file(summary).value("plant", json());
    break;
  }
  const std::string y_unit = plant_unit(plant, "output"), u_unit = plant_unit(plant, "command");
  // One column per spec, in the order of the first variant that ran.
  std::vector<std::string> specs;
  for (const json& v : variants) {
    if (!v.contains("specs")) continue;
    for (const json& spec : v["specs"]) {
      const std::string unit = metric_unit(spec.at("metric").get<std::string>(), y_unit, u_unit);
      specs.push_back(spec_text(spec) + (unit.empty() ? "" : " [" + unit + "]"));
    }
    break;
  }
  html << "<h2>Specs</h2>\n<div class=\"wide\"><table class=\"verdicts\">\n<tr><th>variant</th>"
          "<th>stable</th>";
  for (const std::string& s : specs) html << "<th>" << html_escaped(s) << "</th>";
  html << "</tr>\n";
  for (const json& v : variants) {
    html << "<tr><td>" << html_escaped(v.at("variant").get<std::string>()) << "</td><td>"
         << value_html(v.at("stable")) << "</td>";
    if (!v.contains("specs")) {
      html << "<td class=\"fail\" colspan=\"" << specs.size() << "\">"
           << html_escaped(v.value("error", std::string("no result"))) << "</td>";
    } else {
      for (const json& spec : v["specs"]) {
        html << "<td class=\"" << (spec.at("pass").get<bool>() ? "pass" : "fail") << "\">"
             << (spec.at("pass").get<bool>() ? "PASS " : "FAIL ")
             << value_html(spec.value("value", json())) << "</td>";
      }
    }
    html << "</tr>\n";
  }
  html << "</table></div>\n<h2>Metrics</h2>\n<div class=\"wide\"><table class=\"metrics\">\n"
          "<tr><th>variant</th>";
  std::set<std::string> seen;
  std::vector<std::string> metrics;
  for (const json& v : variants) {
    if (!v.at("metrics").is_object()) continue;
    for (const auto& [key, value] : v["metrics"].items()) {
      if (seen.insert(key).second) metrics.push_back(key);
    }
  }
  for (const std::string& m : metrics)
    html << "<th>" << heading_with_unit(m, y_unit, u_unit) << "</th>";
  html << "</tr>\n";
  for (const json& v : variants) {
    html << "<tr><td>" << html_escaped(v.at("variant").get<std::string>()) << "</td>";
    for (const std::string& m : metrics) {
      const json& values = v.at("metrics");
      html << "<td>" << (values.is_object() ? value_html(values.value(m, json())) : "-") << "</td>";
    }
    html << "</tr>\n";
  }
  html << "</table></div>\n<h2>Plant</h2>\n";
  plant_tables(html, plant, json());
  html << "<h2>Design</h2>\n";
  for (const json& v : variants) {
    html << "<h3>" << html_escaped(v.at("variant").get<std::string>()) << "</h3>\n";
    design_table(html, v.at("controller"));
  }
  figures(html, dir,
          {{"compare", "Output of each variant"}, {"compare_metrics", "Metrics per variant"}});
  save(dir, html, out);
}

namespace {

// Whether analyze --plot draws figures for the run's loop: one with a loop gain, or lifted
// with a gain for one of its loops at least. A discrete plant's analysis (residues, closed
// forms) has none.
bool has_loop_figures(const ScenarioRun& run) {
  if (run.discrete()) return false;
  if (!run.linear_loop().lifted()) return loop_gain(run).has_value();
  const std::vector<CascadeLoopGain> loops = cascade_loop_gains(run.linear_loop());
  return std::any_of(loops.begin(), loops.end(),
                     [](const CascadeLoopGain& loop) { return loop.gain.has_value(); });
}

}  // namespace

void report_run(const RunRequest& request, const ScenarioRun& run, const std::filesystem::path& dir,
                std::ostream& out) {
  plot_response(dir, out);
  if (has_loop_figures(run)) {
    AnalyzeRequest figures{request.scenario_file, request.overrides, false, false, dir, true,
                           request.limits};
    // Of analyze's report only the line naming the figures belongs on a run's terminal.
    std::ostringstream analysis;
    analyze_command(figures, analysis);
    std::istringstream lines(analysis.str());
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("plotted", 0) == 0) out << line << "\n";
    }
  }
  write_run_report(dir, run.scenario().description, out);
}

void report_compare(const std::filesystem::path& dir, const std::string& description,
                    std::ostream& out) {
  plot_compare(dir, out);
  write_compare_report(dir, description, out);
}

}  // namespace cosim
