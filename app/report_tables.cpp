#include "app/report_tables.hpp"

#include <vector>

#include "app/lti_text.hpp"
#include "app/metric_units.hpp"
#include "app/plant_report.hpp"
#include "app/report.hpp"
#include "cosim/core/eigen_conversions.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

using nlohmann::json;

struct Row {
  std::string label, value, unit;  // plain text, escaped when written
};

void write_rows(std::ostream& html, const char* css_class, const char* first_column,
                const std::vector<Row>& rows) {
  html << "<table class=\"" << css_class << "\">\n<tr><th>" << first_column
       << "</th><th>value</th><th>unit</th></tr>\n";
  for (const Row& r : rows) {
    html << "<tr><th>" << html_escaped(r.label) << "</th><td>" << html_escaped(r.value)
         << "</td><td>" << html_escaped(r.unit) << "</td></tr>\n";
  }
  html << "</table>\n";
}

bool numbers(const json& v) {
  if (!v.is_array()) return false;
  for (const json& x : v) {
    if (!x.is_number()) return false;
  }
  return true;
}

// {"num": [...], "den": [...]}: a transfer function in descending powers.
bool is_ratio(const json& v) {
  return v.is_object() && v.contains("num") && v.contains("den") && numbers(v["num"]) &&
         numbers(v["den"]);
}

// {"re": [...], "im": [...]}: roots (poles, zeros).
bool is_roots(const json& v) {
  return v.is_object() && v.contains("re") && v.contains("im") && numbers(v["re"]) &&
         numbers(v["im"]) && v["re"].size() == v["im"].size();
}

std::string ratio_text(const json& v, const std::string& variable) {
  return "(" + polynomial_text(to_eigen(v["num"].get<std::vector<double>>()), variable) + ") / (" +
         polynomial_text(to_eigen(v["den"].get<std::vector<double>>()), variable) + ")";
}

std::string roots_json_text(const json& v) {
  Roots roots;
  for (std::size_t i = 0; i < v["re"].size(); ++i) {
    roots.emplace_back(v["re"][i].get<double>(), v["im"][i].get<double>());
  }
  return roots_text(roots);
}

// The times every controller has; its own keys have the units of its law.
std::string design_unit(const std::string& key) {
  return key == "period" || key == "offset" || key == "delay" ? "s" : "";
}

// Rows of one object of the design, nested objects flattened under their key: a
// transfer function as one row "C(z) = (...) / (...)", roots as one row of complex
// numbers, K beside the states it multiplies (when the design lists them).
void design_rows(std::vector<Row>& rows, const std::string& prefix, const json& object,
                 const std::string& variable, const json& states) {
  const auto label = [&](const std::string& key) {
    return prefix.empty() ? key : prefix + ": " + key;
  };
  if (is_ratio(object)) {
    const std::string name = prefix.empty() ? "C(" + variable + ")" : prefix;
    rows.push_back({name, ratio_text(object, variable), ""});
  }
  if (is_roots(object)) rows.push_back({prefix, roots_json_text(object), ""});
  for (const auto& [key, value] : object.items()) {
    if ((is_ratio(object) && (key == "num" || key == "den")) ||
        (is_roots(object) && (key == "re" || key == "im")) || value.is_null()) {
      continue;
    }
    if (key == "c_of_s" && is_ratio(value)) {
      rows.push_back({"C(s)", ratio_text(value, "s"), ""});
    } else if (key == "K" && numbers(value) && states.is_array() && states.size() == value.size()) {
      std::vector<std::string> gains;
      for (std::size_t i = 0; i < value.size(); ++i) {
        gains.push_back(number_text(value[i].get<double>()) + " (" + states[i].get<std::string>() +
                        ")");
      }
      rows.push_back({label(key), joined(gains), ""});
    } else if (value.is_object()) {
      design_rows(rows, label(key), value, variable, states);
    } else {
      rows.push_back({label(key), report_value(value), design_unit(key)});
    }
  }
}

std::string parameters_text(const json& component) {
  std::vector<std::string> parts;
  const json& units = component.value("units", json::object());
  for (const auto& [name, value] : component.at("parameters").items()) {
    parts.push_back(name + " = " + report_value(value) +
                    (units.contains(name) ? " " + units[name].get<std::string>() : ""));
  }
  return parts.empty() ? "none" : joined(parts);
}

}  // namespace

std::string report_value(const json& v) {
  if (v.is_null()) return "none";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number()) return number_text(v.get<double>());
  if (is_roots(v)) return roots_json_text(v);
  if (v.is_array()) {
    std::vector<std::string> items;
    for (const json& x : v) items.push_back(report_value(x));
    return "[" + joined(items) + "]";
  }
  return v.dump();
}

void metrics_table(std::ostream& html, const json& metrics, const std::string& y_unit,
                   const std::string& u_unit) {
  std::vector<Row> rows;
  for (const auto& [name, value] : metrics.items()) {
    rows.push_back({name, report_value(value), metric_unit(name, y_unit, u_unit)});
  }
  write_rows(html, "metrics", "metric", rows);
}

void design_table(std::ostream& html, const json& controller) {
  if (!controller.is_object()) {
    html << "<p>No controller: the run is open loop.</p>\n";
    return;
  }
  const bool discrete = controller.value("period", 0.0) > 0.0;
  const json& design = controller.value("design", json::object());
  std::vector<Row> rows;
  design_rows(rows, "", controller, discrete ? "z" : "s", design.value("states", json()));
  write_rows(html, "design", "design", rows);
}

void plant_tables(std::ostream& html, const json& plant, const json& analysis) {
  if (!plant.is_object()) return;
  const json& command = plant.at("command");
  const auto unit = [&](const char* role) {
    const std::string u = plant_unit(plant, role);
    return u.empty() ? std::string("not given") : u;
  };
  std::vector<Row> rows{
      {"output y", plant.at("output").value("signal", std::string("y")), unit("output")},
      {"command u", command.value("input", std::string("u")), unit("command")}};
  if (command.contains("drives")) {
    rows.push_back({"command drives", command["drives"].get<std::string>(), ""});
  }
  if (plant.contains("connections") && !plant["connections"].empty()) {
    rows.push_back(
        {"connections", joined(plant["connections"].get<std::vector<std::string>>()), ""});
  }
  const bool linear_model = analysis.is_object() && analysis.contains("plant");
  if (plant.contains("transfer_function")) {  // a discrete plant
    rows.push_back({"P(z)", ratio_text(plant["transfer_function"], "z"), ""});
  } else if (linear_model && is_ratio(analysis["plant"].value("transfer_function", json()))) {
    const json& p = analysis["plant"];
    rows.push_back(
        {"P(s) from " + p.value("input", std::string()) + " to " + p.value("output", std::string()),
         ratio_text(p["transfer_function"], "s"), ""});
    rows.push_back({"DC gain of P", report_value(p.value("dc_gain", json())), ""});
  }
  write_rows(html, "plant", "plant", rows);
  if (!plant.contains("components")) return;
  html << "<table class=\"components\">\n<tr><th>component</th><th>type</th><th>parameters</th>"
          "</tr>\n";
  for (const json& c : plant["components"]) {
    html << "<tr><td>" << html_escaped(c.at("name").get<std::string>()) << "</td><td>"
         << html_escaped(c.at("type").get<std::string>()) << "</td><td>"
         << html_escaped(parameters_text(c)) << "</td></tr>\n";
  }
  html << "</table>\n";
}

}  // namespace cosim
