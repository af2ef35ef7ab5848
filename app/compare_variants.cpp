#include "app/compare_variants.hpp"

#include <algorithm>
#include <cctype>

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

}  // namespace

std::vector<CompareVariant> compare_variants(const Scenario& scenario) {
  std::vector<CompareVariant> variants{{"", "", {}}};
  for (const auto& [key, values] : scenario.compare) {
    std::vector<CompareVariant> next;
    for (const CompareVariant& v : variants) {
      for (const std::string& value : values) {
        CompareVariant w = v;
        w.label += (w.label.empty() ? "" : " ") + last_key(key) + "=" + value;
        w.assignments.push_back(key + "=" + value);
        next.push_back(std::move(w));
      }
    }
    variants = std::move(next);
  }
  const bool continuous = scenario.controller && scenario.controller->type == "continuous";
  const bool has_analog = std::any_of(variants.begin(), variants.end(),
                                      [](const auto& v) { return runs_analog(v.assignments); });
  if (continuous && !has_analog) {
    variants.push_back({"analog baseline", "", {"controller.discretize=none"}});
  }
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (runs_analog(variants[i].assignments)) variants[i].label = "analog baseline";
    variants[i].folder = folder_name(i, variants[i].label);
  }
  return variants;
}

}  // namespace cosim
