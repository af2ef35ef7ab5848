#include "app/compare_command.hpp"
#include "app/scenario_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "app/csv_fields.hpp"
#include "app/plot_command.hpp"
#include "app/progress.hpp"
#include "app/report.hpp"
#include "app/results_folder.hpp"
#include "app/run_output.hpp"
#include "app/summary.hpp"
#include "cosim/analysis/comparison.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/stop_request.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {

namespace {

// Each variant's trace.csv and summary.json (and results.mat) in its folder under variants/.
VariantRunner writing_to(const std::filesystem::path& dir,
                         const std::vector<std::string>& overrides, bool mat) {
  return [dir, overrides, mat](ScenarioRun& run, const CompareVariant& variant, std::size_t) {
    const std::filesystem::path folder = dir / "variants" / variant.folder;
    create_output_folder(folder);
    const RunOutcome outcome =
        run_and_write(run, folder, variant_overrides(overrides, variant), mat);
    return VariantRun{outcome.stats, static_cast<const RunEvaluation&>(outcome)};
  };
}

std::string specs_passed(const VariantResult& r) {
  if (!r.run) return "-";
  const auto& v = r.run->evaluation.verdicts;
  const auto passed = std::count_if(v.begin(), v.end(), [](const auto& x) { return x.pass; });
  return std::to_string(passed) + "/" + std::to_string(v.size());
}

// A step set-point is judged by its step metrics, a sinusoidal one by how it is tracked;
// both by the parameterized metrics their specs ask for.
std::vector<std::string> table_metrics(const Scenario& scenario) {
  const bool tracking = scenario.setpoint->sinusoid_omega_rad_per_s().has_value();
  std::vector<std::string> names =
      tracking ? std::vector<std::string>{"phase_lag_deg", "amplitude_ratio", "iae", "max_abs_u"}
               : std::vector<std::string>{
                     "rise_time", "settling_time_5", "settling_time_2", "overshoot_pct",
                     "iae",       "max_abs_u"};
  const std::vector<std::string> reported = reported_metric_names(scenario);
  names.insert(names.end(),
               reported.begin() + static_cast<std::ptrdiff_t>(spec_metric_names().size()),
               reported.end());
  return names;
}

void print_table(std::ostream& out, const Scenario& scenario,
                 const std::vector<CompareVariant>& variants,
                 const std::vector<VariantResult>& results) {
  const std::vector<std::string> metrics = table_metrics(scenario);
  std::size_t width = 7;
  for (const auto& v : variants) width = std::max(width, v.label.size());
  out << std::left << std::setw(static_cast<int>(width) + 2) << "variant" << std::right
      << std::setw(10) << "max|pole|" << std::setw(9) << "stable";
  // Each metric column is as wide as its name (a labelled one such as
  // time_in_band(band=0.5) is long), and at least 16.
  const auto column = [](const std::string& name) {
    return static_cast<int>(std::max<std::size_t>(16, name.size() + 2));
  };
  for (const auto& m : metrics) out << std::setw(column(m)) << m;
  out << std::setw(7) << "specs"
      << "\n";
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const VariantResult& r = results[i];
    out << std::left << std::setw(static_cast<int>(width) + 2) << variants[i].label << std::right
        << std::setw(10);
    const std::optional<LoopPoles>& loop = r.stability.loop;
    if (!loop) {
      out << "-";
    } else if (loop->discrete) {
      out << std::setprecision(4) << loop->largest_magnitude();
    } else {
      out << "(s-plane)";  // an analog loop: stability is Re < 0, not |z| < 1
    }
    out << std::setw(9) << (r.stable() ? "yes" : "NO");
    for (const auto& m : metrics)
      out << std::setw(column(m)) << std::setprecision(5) << metric_or_nan(r, m);
    out << std::setw(7) << specs_passed(r) << "\n";
  }
}

nlohmann::json variant_json(const CompareVariant& v, const VariantResult& r) {
  nlohmann::json j{{"variant", v.label},
                   {"overrides", v.assignments},
                   {"folder", "variants/" + v.folder},
                   {"stable", r.stable()},
                   {"status", status_name(r.run ? r.run->evaluation.status() : RunStatus::failed)},
                   {"diverging_trace", r.stability.diverging_trace()},
                   {"stability", r.stability.to_json()},
                   {"closed_loop_poles", r.stability.loop ? r.stability.loop->to_json() : nullptr},
                   {"controller", r.controller}};
  if (r.run) {
    j["metrics"] = metrics_json(r.run->evaluation.metrics);
    j["specs"] = specs_json(r.run->evaluation.verdicts);
    j["integrator"] = integrator_json(r.run->stats);
  } else {
    j["metrics"] = nullptr;
    j["error"] = r.failure;
  }
  return j;
}

std::string compare_csv(const Scenario& scenario, const std::vector<CompareVariant>& variants,
                        const std::vector<VariantResult>& results) {
  const std::vector<std::string> metrics = reported_metric_names(scenario);
  std::ostringstream csv;
  csv << std::setprecision(17) << "variant,overrides,pole_max_abs,stable,diverging_trace";
  for (const auto& m : metrics) csv << "," << csv_field(m);
  csv << ",specs_passed,error\n";
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const VariantResult& r = results[i];
    std::string overrides;
    for (const auto& a : variants[i].assignments) overrides += (overrides.empty() ? "" : " ") + a;
    csv << csv_field(variants[i].label) << "," << csv_field(overrides) << ",";
    if (r.stability.loop && r.stability.loop->discrete)
      csv << r.stability.loop->largest_magnitude();
    csv << "," << (r.stable() ? "true" : "false") << ","
        << (r.stability.diverging_trace() ? "true" : "false");
    for (const auto& m : metrics) {
      csv << ",";
      const double v = metric_or_nan(r, m);
      if (std::isfinite(v)) csv << v;
    }
    csv << "," << specs_passed(r) << "," << csv_field(r.failure) << "\n";
  }
  return csv.str();
}

}  // namespace

int compare_command(const RunRequest& request, std::ostream& out, unsigned threads,
                    std::ostream* progress_terminal) {
  const Scenario base = load_scenario(request.scenario_file, request.overrides, request.limits);
  print_warnings(base);
  if (base.compare.empty()) {
    throw InputError(base.file + ": compare: the scenario has no compare section to run");
  }
  if (!base.write_trace && (request.plot || request.report)) {
    throw InputError(base.file +
                     ": log.trace: false writes no variant's trace.csv, which "
                     "--plot and --report draw the responses from");
  }
  const std::vector<CompareVariant> variants =
      compare_variants(base, ScenarioRun(base).has_analog_baseline());
  // Every variant is valid before anything is written: no half-written folder.
  check_variants(request.scenario_file, request.overrides, variants, request.limits);
  const std::filesystem::path dir =
      request.out_dir.value_or(std::filesystem::path("results") / base.name);
  create_output_folder(dir);
  remove_previous_results(dir, ResultsOf::compare);
  Progress progress("compare variants", variants.size(), progress_terminal);
  std::vector<VariantResult> results;
  try {
    results =
        run_variants(request.scenario_file, request.overrides, variants,
                     {threads, request.limits, writing_to(dir, request.overrides, request.mat),
                      [&] { progress.item_done(); }});
  } catch (const Interrupted&) {
    out << "kept        " << (dir / "variants").string()
        << "/: the variants that finished (one that was running says status interrupted in "
           "its summary.json, one that had not started has no folder); no compare.csv or "
           "compare.json\n";
    throw;
  } catch (...) {
    // A compare that cannot finish leaves no half of itself behind: the variants that
    // finished go with it (a failed simulation is a result, not this).
    remove_previous_results(dir, ResultsOf::compare);
    throw;
  }

  nlohmann::json json{{"scenario", base.name}, {"variants", nlohmann::json::array()}};
  for (std::size_t i = 0; i < variants.size(); ++i) {
    json["variants"].push_back(variant_json(variants[i], results[i]));
  }
  AtomicFile json_file(dir / "compare.json");
  json_file.stream() << json.dump(2) << "\n";
  AtomicFile csv_file(dir / "compare.csv");
  csv_file.stream() << compare_csv(base, variants, results);
  json_file.commit();
  csv_file.commit();

  out << "scenario    " << base.name << ": " << variants.size() << " variants\n";
  print_table(out, base, variants, results);
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (!results[i].run) {
      out << "failed      " << variants[i].label << ": " << results[i].failure << "\n";
    }
  }
  out << "wrote       " << (dir / "compare.csv").string() << ", " << (dir / "compare.json").string()
      << ", " << (dir / "variants").string() << "/\n";
  const bool figures = request.report || request.plot;
  if (figures && can_draw_figures(request.report ? "figures and report.html" : "figures")) {
    if (request.report) {
      report_compare(dir, base.description, out);
    } else {
      plot_compare(dir, out);
    }
  }
  return 0;
}

}  // namespace cosim
