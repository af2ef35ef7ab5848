// The scenario's parameter tree (core/parameter_node, core/parameter_map) built from YAML
// text (assembly/yaml_document) and edited by --set (assembly/scenario_overrides).
#include <catch2/catch.hpp>
#include <cmath>

#include "assembly/yaml_document.hpp"
#include "cosim/assembly/scenario_overrides.hpp"
#include "cosim/core/error.hpp"
#include "cosim/core/name_suggestion.hpp"
#include "cosim/core/parameter_map.hpp"
#include "cosim/core/resource_limits.hpp"
#include "cosim/core/text.hpp"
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

TEST_CASE("an alias is a copy of the value it names, counted in yaml_values", "[parameters]") {
  // The values by hand: the root mapping, key a, the list and its 2 items, key b and the
  // alias's copy of the list (3): 9.
  const std::string text = "a: &x [1, 2]\nb: *x\n";
  ResourceLimits nine;
  nine.set(Limit::yaml_values, 9);
  const ParameterNode root = parse_yaml_text(text, "p.yaml", nine);
  REQUIRE(root.find("b")->is_list());
  CHECK((*root.find("b"))[1].text() == "2");
  ResourceLimits eight = nine;
  eight.set(Limit::yaml_values, 8);
  CHECK_THROWS_WITH(parse_yaml_text(text, "p.yaml", eight),
                    Catch::Equals("p.yaml:2: values in the document, its aliases expanded, so far: "
                                  "9, above the limit of 8 (raise it with --limit "
                                  "yaml_values=N)"));
  // Inside the value it names, an alias would be endless.
  CHECK_THROWS_WITH(parse_yaml_text("a: &x {b: [1, *x]}\n", "p.yaml"),
                    Catch::Equals("p.yaml:1: an alias refers to the value it is part of (anchored "
                                  "at line 1): the value would be endless"));
}

TEST_CASE("nesting is read to kMaxNestingDepth levels and refused past it", "[parameters]") {
  // The root mapping is one level: a list nested n deep under key a is n + 1.
  const auto nested = [](int n) {
    return "a: " + std::string(n, '[') + std::string(n, ']') + "\n";
  };
  CHECK_NOTHROW(parse_yaml_text(nested(kMaxNestingDepth - 1), "p.yaml"));
  CHECK_THROWS_WITH(parse_yaml_text(nested(kMaxNestingDepth), "p.yaml"),
                    Catch::Equals("p.yaml:1: lists and mappings nested deeper than 100 levels"));
}

TEST_CASE("a mapping of more than kMaxMappingKeys keys is refused", "[parameters]") {
  std::string text;
  for (std::size_t i = 0; i < kMaxMappingKeys; ++i) text += "k" + std::to_string(i) + ": 1\n";
  CHECK(parse_yaml_text(text, "p.yaml").size() == kMaxMappingKeys);
  CHECK_THROWS_WITH(parse_yaml_text(text + "one_more: 1\n", "p.yaml"),
                    Catch::Equals("p.yaml:1001: more than 1000 keys in one mapping"));
}

TEST_CASE("UTF-8 is checked byte by byte", "[parameters]") {
  CHECK(invalid_utf8_at("plain, \xc3\xa9t\xc3\xa9, \xe2\x82\xac, \xf0\x9f\x98\x80") ==
        std::nullopt);
  CHECK(invalid_utf8_at("ab\xff") == 2u);            // never a UTF-8 byte
  CHECK(invalid_utf8_at("a\x80") == 1u);             // a continuation without its lead
  CHECK(invalid_utf8_at("a\xc3") == 1u);             // truncated
  CHECK(invalid_utf8_at("\xc0\xaf") == 0u);          // overlong '/'
  CHECK(invalid_utf8_at("\xed\xa0\x80") == 0u);      // a UTF-16 surrogate, U+D800
  CHECK(invalid_utf8_at("\xf4\x90\x80\x80") == 0u);  // above U+10FFFF
  CHECK_THROWS_WITH(parse_yaml_text("name: ok\nother: b\xffz\n", "p.yaml"),
                    Catch::Equals("p.yaml:2: not valid UTF-8 (a scenario is UTF-8 text; byte 17 is "
                                  "not)"));
}

TEST_CASE("a limit is set by name and counts print every digit", "[parameters]") {
  ResourceLimits limits;
  apply_limit(limits, "log_rows=5e6");
  CHECK(limits.value(Limit::log_rows) == 5000000);
  CHECK(limits.excess(Limit::log_rows, 5e6, "rows") == std::nullopt);
  CHECK(limits.excess(Limit::log_rows, 5e6 + 1, "rows") ==
        "rows: 5000001, above the limit of 5000000 (raise it with --limit log_rows=N)");
  CHECK(count_text(1e300) == "1e+300");
  CHECK_THROWS_WITH(apply_limit(limits, "log_rows=-1"),
                    Catch::StartsWith("--limit log_rows=-1: the limit must be a whole number"));
}
