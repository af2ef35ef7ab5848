#include "app/controller_text.hpp"

#include <algorithm>
#include <complex>
#include <string>

#include "cosim/core/text.hpp"

namespace cosim {

namespace {

using nlohmann::json;

constexpr const char* kIndent = "            ";  // under the value of "controller  "

bool is_roots(const json& v) {
  return v.is_object() && v.size() == 2 && v.contains("re") && v.contains("im");
}

// Roots {re: [...], im: [...]} as "[0.5+0.2j, 0.5-0.2j]".
std::string roots_text(const json& v) {
  const json &re = v.at("re"), &im = v.at("im");
  std::string text;
  for (std::size_t i = 0; i < re.size(); ++i) {
    text += (i == 0 ? "" : ", ") +
            number_text(std::complex<double>(re[i].get<double>(), im[i].get<double>()));
  }
  return "[" + text + "]";
}

// "TYPE, period T s: key = value, ..." over the scalar and list entries; the mappings
// (design, observer, ...) follow on lines of their own under `indent`.
void print_one(std::ostream& out, const json& c, const std::string& indent) {
  out << c.value("type", std::string("controller"));
  if (c.contains("period")) out << ", period " << number_text(c["period"].get<double>()) << " s";
  std::string entries;
  for (auto it = c.begin(); it != c.end(); ++it) {
    const std::string& key = it.key();
    if (key == "type" || key == "period" || key == "name" || key == "closed_loop_poles") continue;
    if (it.value().is_object() && !is_roots(it.value())) continue;
    entries += (entries.empty() ? ": " : ", ") + key + " = " + description_value_text(it.value());
  }
  out << entries << "\n";
  for (auto it = c.begin(); it != c.end(); ++it) {
    if (it.key() == "closed_loop_poles" || !it.value().is_object() || is_roots(it.value()))
      continue;
    out << indent << it.key() << ": " << description_entries_text(it.value()) << "\n";
  }
}

}  // namespace

std::string description_value_text(const json& v) {
  if (v.is_number()) return number_text(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_null()) return "none";
  if (is_roots(v)) return roots_text(v);
  std::string text;
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      text += (i == 0 ? "" : ", ") + description_value_text(v[i]);
    return "[" + text + "]";
  }
  return "{" + description_entries_text(v) + "}";
}

std::string description_entries_text(const json& v) {
  std::string text;
  for (auto it = v.begin(); it != v.end(); ++it) {
    text += (it == v.begin() ? "" : ", ") + it.key() + " = " + description_value_text(it.value());
  }
  return text;
}

bool loops_nest(const json& loops) {
  return std::any_of(loops.begin(), loops.end(), [&](const json& loop) {
    const std::string reference = loop.value("reference", std::string());
    return std::any_of(loops.begin(), loops.end(), [&](const json& other) {
      return other.value("name", std::string()) == reference;
    });
  });
}

void print_controller_text(std::ostream& out, const json& controller) {
  out << "controller  ";
  if (controller.contains("loops")) {
    const json& loops = controller["loops"];
    out << loops.size() << " loops" << (loops_nest(loops) ? ", outer first" : "") << "\n";
    for (const json& loop : controller["loops"]) {
      out << kIndent << loop.value("name", std::string()) << ": ";
      print_one(out, loop, std::string(kIndent) + "  ");
    }
  } else {
    print_one(out, controller, kIndent);
  }
  if (controller.contains("closed_loop_poles")) {
    const json& poles = controller["closed_loop_poles"];
    out << kIndent << "closed-loop poles " << roots_text(poles) << " ("
        << poles.value("plane", std::string("z")) << "-plane"
        << (poles.value("period", 0.0) > 0.0
                ? ", over " + number_text(poles["period"].get<double>()) + " s"
                : std::string())
        << ")\n";
  }
}

}  // namespace cosim
