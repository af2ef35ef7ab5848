#include "cosim/analysis/comparison.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "cosim/analysis/work_queue.hpp"
#include "cosim/core/error.hpp"

namespace cosim {

namespace {

std::string last_key(const std::string& path) { return path.substr(path.rfind('.') + 1); }

std::string folder_name(std::size_t index, const std::string& label) {
  std::string safe;
  for (const char c : label) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-';
    safe += keep ? c : '_';
  }
  // The index keeps folders unique and in variant order.
  std::string number = std::to_string(index + 1);
  if (number.size() < 2) number.insert(0, "0");
  return number + "_" + safe;
}

bool runs_analog(const std::vector<std::string>& assignments) {
  return std::any_of(assignments.begin(), assignments.end(), [](const std::string& a) {
    return a == "controller.discretize=none" || a == "controller.discretize.method=none";
  });
}

// Where a variant's error belongs: "FILE:LINE: compare.KEY" of the entry whose value fails
// with the file alone, else (only the combination fails) of its first entry.
std::string blamed_entry(const std::filesystem::path& scenario_file,
                         const std::vector<std::string>& overrides, const CompareVariant& variant,
                         const ResourceLimits& limits) {
  const auto entry = [&](std::size_t i) {
    const std::string& a = variant.assignments[i];
    return variant.locations[i] + ": compare." + a.substr(0, a.find('='));
  };
  for (std::size_t i = 0; i < variant.locations.size(); ++i) {
    std::vector<std::string> alone = overrides;
    alone.push_back(variant.assignments[i]);
    try {
      ScenarioRun(load_scenario(scenario_file, alone, limits));
    } catch (const InputError&) {
      return entry(i);
    }
  }
  return variant.locations.empty() ? scenario_file.string() + ": compare" : entry(0);
}

// The variant built, not run: the file with the overrides, then the variant's assignments.
// Its errors name the variant and its compare entry, since the file alone is valid.
ScenarioRun build_variant(const std::filesystem::path& scenario_file,
                          const std::vector<std::string>& overrides, const CompareVariant& variant,
                          const ResourceLimits& limits) {
  try {
    return ScenarioRun(load_scenario(scenario_file, variant_overrides(overrides, variant), limits));
  } catch (const InputError& e) {
    throw InputError(blamed_entry(scenario_file, overrides, variant, limits) + ": variant '" +
                     variant.label + "': " + e.what());
  }
}

// The variant built from the file, its linear loop's poles and report, and its run.
VariantResult build_and_run(const std::filesystem::path& scenario_file,
                            const std::vector<std::string>& overrides,
                            const CompareVariant& variant, std::size_t index,
                            const ComparisonOptions& options) {
  ScenarioRun run = build_variant(scenario_file, overrides, variant, options.limits);
  VariantResult result;
  result.controller = controller_report(run);
  try {
    result.run = options.run_variant(run, variant, index);
    result.stability = result.run->evaluation.stability;
  } catch (const SimulationError& e) {
    result.stability = loop_stability(run);
    result.failure = e.what();
  }
  return result;
}

}  // namespace

std::vector<std::string> variant_overrides(const std::vector<std::string>& overrides,
                                           const CompareVariant& variant) {
  std::vector<std::string> assignments = overrides;
  assignments.insert(assignments.end(), variant.assignments.begin(), variant.assignments.end());
  return assignments;
}

std::vector<CompareVariant> compare_variants(const Scenario& scenario, bool has_analog_baseline) {
  std::vector<CompareVariant> variants{{"", "", {}, {}}};
  for (const CompareAxis& axis : scenario.compare) {
    std::vector<CompareVariant> next;
    for (const CompareVariant& v : variants) {
      for (std::size_t i = 0; i < axis.values.size(); ++i) {
        CompareVariant w = v;
        w.label += (w.label.empty() ? "" : " ") + last_key(axis.key) + "=" + axis.values[i];
        w.assignments.push_back(axis.key + "=" + axis.values[i]);
        w.locations.push_back(axis.locations[i]);
        next.push_back(std::move(w));
      }
    }
    variants = std::move(next);
  }
  const bool listed = std::any_of(variants.begin(), variants.end(),
                                  [](const auto& v) { return runs_analog(v.assignments); });
  if (has_analog_baseline && !listed) {
    variants.push_back({"analog baseline", "", {"controller.discretize=none"}, {}});
  }
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (runs_analog(variants[i].assignments)) variants[i].label = "analog baseline";
    variants[i].folder = folder_name(i, variants[i].label);
  }
  return variants;
}

double metric_or_nan(const VariantResult& result, const std::string& name) {
  const std::optional<double> v =
      result.run ? find_metric(result.run->evaluation.metrics, name) : std::nullopt;
  return v && std::isfinite(*v) ? *v : std::numeric_limits<double>::quiet_NaN();
}

VariantRun run_in_memory(ScenarioRun& run, const CompareVariant&, std::size_t) {
  VariantRun r;
  r.stats = run.run({});
  r.evaluation = evaluate_run(run);
  return r;
}

void check_variants(const std::filesystem::path& scenario_file,
                    const std::vector<std::string>& overrides,
                    const std::vector<CompareVariant>& variants, const ResourceLimits& limits) {
  for (const CompareVariant& variant : variants) {
    build_variant(scenario_file, overrides, variant, limits);
  }
}

std::vector<VariantResult> run_variants(const std::filesystem::path& scenario_file,
                                        const std::vector<std::string>& overrides,
                                        const std::vector<CompareVariant>& variants,
                                        const ComparisonOptions& options) {
  std::vector<VariantResult> results(variants.size());
  run_work_queue(
      variants.size(), options.threads,
      [&](std::size_t i) {
        results[i] = build_and_run(scenario_file, overrides, variants[i], i, options);
      },
      options.item_done);
  return results;
}

}  // namespace cosim
