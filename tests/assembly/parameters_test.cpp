// The scenario's parameter tree (core/parameter_node, core/parameter_map) built from YAML
// text (assembly/yaml_document) and edited by --set (assembly/scenario_overrides).
#include <catch2/catch.hpp>
#include <cmath>

#include "assembly/yaml_document.hpp"
#include "cosim/assembly/scenario_overrides.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/name_suggestion.hpp"
#include "cosim/core/parameter_map.hpp"
#include "tests/temp_dir.hpp"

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
  CHECK_THROWS_WITH(
      plant.reject_unknown_keys(),
      Catch::Contains("p.yaml:4: plant.colour: unknown key 'colour' (known here: tau)"));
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
  apply_override(root, "controller.period=0.05", "p.yaml");
  apply_override(root, "controller.offset=0.01", "p.yaml");
  apply_override(root, "specs.0.max=2", "p.yaml");
  apply_override(root, "sensor.quantization.step=0.5", "p.yaml");  // new mappings on the way
  ParameterMap m(root, "p.yaml", "");
  ParameterMap c = m.map("controller");
  CHECK(c.number("period") == 0.05);
  CHECK(c.number("offset") == 0.01);
  // The mapping is the file's, as a --set changed it.
  CHECK_THROWS_WITH(c.number("missing"),
                    Catch::Contains("p.yaml:2 (changed by --set): controller.missing: missing"));
  CHECK(m.sequence("specs")[0].find("max")->text() == "2");
  CHECK(m.map("sensor").map("quantization").number("step") == 0.5);
  // A value set on the command line says so where a line would stand.
  ParameterNode bad = root;
  apply_override(bad, "controller.period=-1", "p.yaml");
  ParameterMap bad_controller = ParameterMap(bad, "p.yaml", "").map("controller");
  CHECK_THROWS_WITH(bad_controller.positive_number("period"),
                    Catch::Contains("p.yaml (--set): controller.period: must be > 0"));
  CHECK_THROWS_WITH(apply_override(root, "specs.3.max=1", "p.yaml"),
                    Catch::StartsWith("p.yaml (--set): specs.3.max=1: ") &&
                        Catch::Contains("'3' is not an index of that list (1 items)"));
  CHECK_THROWS_WITH(apply_override(root, "controller.period.x=1", "p.yaml"),
                    Catch::Contains("'period' is a value, not a mapping"));
}

TEST_CASE("edit distance: insertions, deletions, substitutions, swaps, case ignored",
          "[parameters]") {
  // Counted by hand: kitten -> sitten -> sittin -> sitting.
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(edit_distance("perod", "period") == 1);   // one letter left out
  CHECK(edit_distance("peirod", "period") == 1);  // two neighbours swapped
  CHECK(edit_distance("Kp", "kp") == 0);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("abc", "abc") == 0);
}

TEST_CASE("the name a misspelling likely meant: case first, then one or two edits",
          "[parameters]") {
  CHECK(likely_meant("kp", {"Kd", "Kp", "Ki"}) == "Kp");
  CHECK(likely_meant("perod", {"type", "period", "offset"}) == "period");
  CHECK(likely_meant("max_stpe", {"rtol", "atol", "max_step"}) == "max_step");
  CHECK(likely_meant("initial_stat", {"initial_state"}) == "initial_state");
  CHECK(likely_meant("inital_stat", {"initial_state"}) == "initial_state");  // two edits, long
  CHECK_FALSE(likely_meant("peiod_s", {"period"}));  // two edits from a short name
  // A short name's neighbour one letter away is another name, not a misspelling.
  CHECK_FALSE(likely_meant("Kd", {"Kp"}));
  CHECK_FALSE(likely_meant("x1", {"x2"}));
  CHECK_FALSE(likely_meant("ru", {"run"}));
  CHECK(likely_meant("rnu", {"run", "compare"}) == "run");  // but two swapped letters are
  CHECK_FALSE(likely_meant("colour", {"tau", "J"}));
}

TEST_CASE("a misspelled key is reported as unknown, with the key it likely means", "[parameters]") {
  ParameterMap pid = parse("controller:\n  type: pid\n  kp: 2.0\n  Ki: 1.0\n").map("controller");
  CHECK(pid.string("type") == "pid");
  // Asked for before the misspelling is ever reached: not "Kp: missing".
  CHECK_THROWS_WITH(
      pid.number("Kp"),
      Catch::Contains("p.yaml:3: controller.kp: unknown key 'kp' (did you mean 'Kp'?)"));
  // A key that is merely missing is still reported as missing.
  CHECK_THROWS_WITH(pid.number("Kd"), Catch::Contains("controller.Kd: missing (required)"));

  ParameterMap solver = parse("solver:\n  method: bdf\n  perod: 1\n").map("solver");
  CHECK(solver.optional_number("period") == std::nullopt);
  CHECK(solver.string("method") == "bdf");
  CHECK_THROWS_WITH(solver.reject_unknown_keys(),
                    Catch::Contains("p.yaml:3: solver.perod: unknown key 'perod' (did you mean "
                                    "'period'?)"));
}

TEST_CASE("an override: a quoted key holds dots, a value in brackets is a list", "[parameters]") {
  ParameterNode root = parse_yaml_text(
      "plant:\n  initial_state: {rotor.w: 0.0}\ncontroller:\n  zeros: [-3]\n", "p.yaml");
  apply_override(root, "plant.initial_state.\"rotor.w\"=5", "p.yaml");
  apply_override(root, "controller.zeros=[-1, -2]", "p.yaml");
  apply_override(root, "controller.gains={a: 1, b: [2]}", "p.yaml");
  ParameterMap m(root, "p.yaml", "");
  CHECK(m.map("plant").map("initial_state").number("rotor.w") == 5.0);
  ParameterMap c = m.map("controller");
  CHECK(c.numbers("zeros") == std::vector<double>{-1.0, -2.0});
  CHECK(c.map("gains").number("a") == 1.0);
  CHECK(c.map("gains").numbers("b") == std::vector<double>{2.0});
  // The list came from the command line: its items are located there, not on a line.
  apply_override(root, "controller.zeros=[-1, x]", "p.yaml");
  CHECK_THROWS_WITH(ParameterMap(root, "p.yaml", "").map("controller").numbers("zeros"),
                    Catch::Contains("p.yaml (--set): controller.zeros: expected a finite number, "
                                    "got 'x'"));
  CHECK_THROWS_WITH(apply_override(root, "controller.zeros=[-1, -2", "p.yaml"),
                    Catch::StartsWith("p.yaml (--set): controller.zeros=[-1, -2: not valid YAML"));
  CHECK_THROWS_WITH(apply_override(root, "plant.\"initial_state.x=1", "p.yaml"),
                    Catch::Contains("opening quote is not closed"));
  CHECK_THROWS_WITH(apply_override(root, "plant.\"initial\"_state=1", "p.yaml"),
                    Catch::Contains("a quote must enclose a whole key"));
}

TEST_CASE("an override compare.KEY: the rest of the path is one entry of compare:",
          "[parameters]") {
  ParameterNode root = parse_yaml_text("compare:\n  controller.period: [0.1, 0.05]\n", "p.yaml");
  apply_override(root, "compare.controller.period=[0.2]", "p.yaml");
  apply_override(root, "compare.\"controller.discretize\"=[tustin, zoh]", "p.yaml");
  apply_override(root, "compare.plant.initial_state.\"rotor.w\"=[1, 2]", "p.yaml");
  ParameterMap compare = ParameterMap(root, "p.yaml", "").map("compare");
  CHECK(compare.keys() == std::vector<std::string>{"controller.period", "controller.discretize",
                                                   "plant.initial_state.\"rotor.w\""});
  CHECK(compare.numbers("controller.period") == std::vector<double>{0.2});
  CHECK(compare.strings("controller.discretize") == std::vector<std::string>{"tustin", "zoh"});
}

TEST_CASE("a folder given as the scenario file is a clear error", "[parameters]") {
  const cosim::test::TempDir dir;
  CHECK_THROWS_WITH(
      load_yaml_file(dir.path().string()),
      Catch::Equals(dir.path().string() + ": cannot read the scenario file: it is a folder"));
  CHECK_THROWS_WITH(load_yaml_file((dir.path() / "none.yaml").string()),
                    Catch::Equals((dir.path() / "none.yaml").string() +
                                  ": cannot read the scenario file: No such file or directory"));
}
