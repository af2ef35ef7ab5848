// Signals as scenario files write them (assembly/signal_parser), read from YAML text.
#include "cosim/assembly/signal_parser.hpp"

#include <catch2/catch.hpp>

#include "assembly/yaml_document.hpp"

using namespace cosim;

TEST_CASE("alternating and geometric parse with their period or the discrete plant's", "[signal]") {
  const auto parse = [](const std::string& text, std::optional<double> period_s) {
    SignalReading reading{"s.yaml", {}, 10.0, period_s};
    return parse_signal(parse_yaml_text(text, "s.yaml"), "setpoint", reading);
  };
  CHECK(parse("{type: alternating}", 0.1)->value(0.3) == -1.0);
  CHECK(parse("{type: alternating, period: 1, amplitude: 3}", 0.1)->value(0.3) == 3.0);
  CHECK(parse("{type: geometric, ratio: 2}", 1.0)->value(5.0) == 32.0);
  CHECK_THROWS_WITH(parse("{type: alternating}", std::nullopt),
                    Catch::Contains("setpoint.period: missing"));
  CHECK_THROWS_WITH(parse("{type: geometric, period: 1}", 1.0),
                    Catch::Contains("setpoint.ratio: missing"));
}
