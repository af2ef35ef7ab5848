#include "app/compare_command.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <iomanip>
#include <sstream>
#include <thread>

#include "app/compare_variants.hpp"
#include "app/plot_command.hpp"
#include "app/progress.hpp"
#include "app/report.hpp"
#include "app/run_output.hpp"
#include "cosim/analysis/loop_poles.hpp"
#include "cosim/core/error.hpp"
#include "cosim/engine/atomic_file.hpp"

namespace cosim {

namespace {

struct VariantResult {
  std::optional<RunOutcome> outcome;  // empty when the simulation failed
  std::optional<LoopPoles> loop;
  nlohmann::json controller;
  bool diverging = false;  // the trace's error grows
  std::string failure;     // the simulation's error, when it failed

  bool stable() const { return outcome && !diverging && (!loop || loop->stable()); }
};

// The trace says "unstable" when the tracking error over the last quarter of the run
// peaks above twice its peak over the first quarter: a stable loop's error has decayed
// by then, an unstable one's has grown.
bool error_grows(const MemoryLog& log) {
  if (log.t_s.size() < 8) return false;
  const double t0 = log.t_s.front();
  const double span = log.t_s.back() - t0;
  double first = 0.0, last = 0.0;
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    const double e = std::abs(log.r[i] - log.y[i]);
    if (log.t_s[i] <= t0 + 0.25 * span) first = std::max(first, e);
    if (log.t_s[i] >= t0 + 0.75 * span) last = std::max(last, e);
  }
  return !(last <= 2.0 * first);
}

VariantResult run_variant(const RunRequest& request, const CompareVariant& variant,
                          const std::filesystem::path& dir) {
  std::vector<std::string> overrides = request.overrides;
  overrides.insert(overrides.end(), variant.assignments.begin(), variant.assignments.end());
  ScenarioRun run(load_scenario(request.scenario_file, overrides));
  VariantResult result;
  result.loop = loop_poles(run);
  result.controller = controller_report(run);
  create_output_folder(dir);
  try {
    result.outcome = run_and_write(run, dir, request.mat);
    result.diverging = error_grows(run.trace());
  } catch (const SimulationError& e) {
    result.failure = e.what();
  }
  return result;
}

// Runs variant i on whichever worker takes it; results land at their index, so the
// output is the same for any number of threads. An input error stops the comparison.
std::vector<VariantResult> run_all(const RunRequest& request,
                                   const std::vector<CompareVariant>& variants,
                                   const std::filesystem::path& dir, unsigned threads,
                                   std::ostream* progress_terminal) {
  Progress progress("compare variants", variants.size(), progress_terminal);
  std::vector<VariantResult> results(variants.size());
  std::vector<std::exception_ptr> errors(variants.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < variants.size(); i = next++) {
      try {
        results[i] = run_variant(request, variants[i], dir / "variants" / variants[i].folder);
      } catch (...) {
        errors[i] = std::current_exception();
      }
      progress.item_done();
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(variants.size()));
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return results;
}

// From the variant's summary: a variant whose overrides change a spec's parameter
// reports that metric under another label, and shows NaN in this column.
double metric_or_nan(const VariantResult& r, const std::string& name) {
  if (!r.outcome) return std::numeric_limits<double>::quiet_NaN();
  const nlohmann::json& metrics = r.outcome->summary.at("metrics");
  const auto it = metrics.find(name);
  return it == metrics.end() || it->is_null() ? std::numeric_limits<double>::quiet_NaN()
                                              : it->get<double>();
}

std::string specs_passed(const VariantResult& r) {
  if (!r.outcome) return "-";
  const auto& v = r.outcome->verdicts;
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
    if (!r.loop) {
      out << "-";
    } else if (r.loop->discrete) {
      out << std::setprecision(4) << r.loop->largest_magnitude();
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
                   {"diverging_trace", r.diverging},
                   {"closed_loop_poles", r.loop ? r.loop->to_json() : nullptr},
                   {"controller", r.controller}};
  if (r.outcome) {
    j["metrics"] = r.outcome->summary["metrics"];
    j["specs"] = r.outcome->summary["specs"];
    j["integrator"] = r.outcome->summary["integrator"];
  } else {
    j["metrics"] = nullptr;
    j["error"] = r.failure;
  }
  return j;
}

std::string csv_field(std::string text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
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
    if (r.loop && r.loop->discrete) csv << r.loop->largest_magnitude();
    csv << "," << (r.stable() ? "true" : "false") << "," << (r.diverging ? "true" : "false");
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
  const Scenario base = load_scenario(request.scenario_file, request.overrides);
  if (base.compare.empty()) {
    throw InputError(base.file + ": compare: the scenario has no compare section to run");
  }
  const std::vector<CompareVariant> variants = compare_variants(base);
  const std::filesystem::path dir =
      request.out_dir.value_or(std::filesystem::path("results") / base.name);
  create_output_folder(dir);
  const std::vector<VariantResult> results =
      run_all(request, variants, dir, threads, progress_terminal);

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
    if (!results[i].outcome) {
      out << "failed      " << variants[i].label << ": " << results[i].failure << "\n";
    }
  }
  out << "wrote       " << (dir / "compare.csv").string() << ", " << (dir / "compare.json").string()
      << ", " << (dir / "variants").string() << "/\n";
  if (request.report) {
    report_compare(dir, base.description, out);
  } else if (request.plot) {
    plot_compare(dir, out);
  }
  return 0;
}

}  // namespace cosim
