// The scenario's parameter tree (core/parameter_node, core/parameter_map) built from YAML
// text (assembly/yaml_document) and edited by --set (assembly/scenario_overrides).
#include <catch2/catch.hpp>
#include <cmath>

#include "assembly/yaml_document.hpp"
#include "cosim/assembly/scenario_overrides.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/parameter_map.hpp"

using namespace cosim;

namespace {

ParameterMap parse(const std::string& text) {
  return ParameterMap(parse_yaml_text(text, "p.yaml"), "p.yaml", "");
}

}  // namespace

TEST_CASE("numbers read as YAML writes them", "[parameters]") {
  ParameterMap m = parse("a: 1e-3\nb: -2\nc: 0.5\nd: +.inf\ne: .nan\nf: 12abc\ng: [1, 2]\n");
  CHECK(m.number("a") == 1e-3);
  CHECK(m.number("b") == -2.0);
  CHECK(m.number("c") == 0.5);
  const ParameterNode& root = m.root();
  CHECK(std::isinf(*root.find("d")->number()));
  CHECK(std::isnan(*root.find("e")->number()));
  CHECK_FALSE(root.find("f")->number().has_value());
  CHECK_FALSE(root.find("g")->number().has_value());
  // A finite number is what a parameter asks for.
  CHECK_THROWS_WITH(m.number("d"), Catch::Contains("p.yaml:4: d: expected a finite number"));
  CHECK_THROWS_WITH(m.number("f"),
                    Catch::Contains("p.yaml:6: f: expected a finite number, got '12abc'"));
}

TEST_CASE("every node keeps its line, and unknown keys are named at theirs", "[parameters]") {
  ParameterMap m = parse("name: x\nplant:\n  tau: 0.1\n  colour: red\n");
  ParameterMap plant = m.map("plant");
  CHECK(plant.number("tau") == 0.1);
  CHECK_THROWS_WITH(plant.reject_unknown_keys(),
                    Catch::Contains("p.yaml:4: plant.colour: unknown key (known here: tau)"));
  CHECK_THROWS_WITH(plant.number("J"), Catch::Contains("p.yaml:3: plant.J: missing (required)"));
}

TEST_CASE("a key written twice in one mapping is refused with its line", "[parameters]") {
  CHECK_THROWS_WITH(parse_yaml_text("a: 1\nb:\n  period: 0.1\n  period: 0.2\n", "p.yaml"),
                    Catch::Contains("p.yaml:4: key 'period' is written twice"));
  // The same key in two different mappings is fine.
  CHECK_NOTHROW(parse_yaml_text("a: {period: 1}\nb: {period: 2}\n", "p.yaml"));
}

TEST_CASE("an override (--set) replaces a value, adds a key, indexes a list", "[parameters]") {
  ParameterNode root =
      parse_yaml_text("controller:\n  period: 0.1\nspecs:\n  - {max: 1}\n", "p.yaml");
  apply_override(root, "controller.period=0.05");
  apply_override(root, "controller.offset=0.01");
  apply_override(root, "specs.0.max=2");
  apply_override(root, "sensor.quantization.step=0.5");  // new mappings on the way
  ParameterMap m(root, "p.yaml", "");
  ParameterMap c = m.map("controller");
  CHECK(c.number("period") == 0.05);
  CHECK(c.number("offset") == 0.01);
  CHECK_THROWS_WITH(c.number("missing"), Catch::Contains("p.yaml:2: controller.missing"));
  CHECK(m.sequence("specs")[0].find("max")->text() == "2");
  CHECK(m.map("sensor").map("quantization").number("step") == 0.5);
  // A value set on the command line says so where a line would stand.
  ParameterNode bad = root;
  apply_override(bad, "controller.period=-1");
  ParameterMap bad_controller = ParameterMap(bad, "p.yaml", "").map("controller");
  CHECK_THROWS_WITH(bad_controller.positive_number("period"),
                    Catch::Contains("p.yaml (--set): controller.period: must be > 0"));
  CHECK_THROWS_WITH(apply_override(root, "specs.3.max=1"),
                    Catch::Contains("'3' is not an index of that list (1 items)"));
  CHECK_THROWS_WITH(apply_override(root, "controller.period.x=1"),
                    Catch::Contains("'period' is a value, not a mapping"));
}
