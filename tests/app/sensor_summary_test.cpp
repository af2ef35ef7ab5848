// `cosim run` says which named sensors the run read through and how: a `sensor` line each
// in the terminal summary and summary.json's `sensors`, with what the file asked for
// (scenarios/generic/two_zone_temperature.yaml with a filtered sensor ticking on its own,
// and without its specs: heater2's loop gain has none then), and no `sensors` key in a
// scenario without them.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cosim_command.hpp"
#include "tests/temp_dir.hpp"

using cosim::test::read_text;
using cosim::test::run_cosim;
using cosim::test::TempDir;

namespace {

const std::string kZones = COSIM_SOURCE_DIR "/scenarios/generic/two_zone_temperature.yaml";

}  // namespace

TEST_CASE("cosim run reports each named sensor's output, ticks, filter and noise",
          "[exe][sensors]") {
  const TempDir dir;
  const auto out = dir.path() / "out";
  const auto o =
      run_cosim(dir, "run '" + kZones + "' --out '" + out.string() +
                         "' --set 'sensors={zone2: {output: rooms.T2, period: 0.75, anti_aliasing: "
                         "{cutoff_hz: 0.2}, noise: {std: 0.01, seed: 4}, quantization: 0.001}}' "
                         "--set controllers.0.feedback=zone2 --set 'specs=[]'");
  REQUIRE(o.exit_status == 0);
  CHECK_THAT(o.stdout_text,
             Catch::Contains("sensor      zone2: rooms.T2, every 0.75 s, anti-aliasing filter "
                             "0.2 Hz, noise std 0.01 (seed 4), quantization 0.001\n"));
  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  REQUIRE(summary["sensors"].size() == 1);
  const nlohmann::json& sensor = summary["sensors"][0];
  CHECK(sensor["name"] == "zone2");
  CHECK(sensor["output"] == "rooms.T2");
  CHECK(sensor["period"] == 0.75);
  CHECK(sensor["offset"] == 0.0);
  CHECK(sensor["anti_aliasing_cutoff_hz"] == 0.2);
  CHECK(sensor["noise_std"] == 0.01);
  CHECK(sensor["noise_signal"] == false);
  CHECK(sensor["seed"] == 4);
  CHECK(sensor["quantization"] == 0.001);

  const auto plain = dir.path() / "plain";
  const auto p = run_cosim(dir, "run '" + kZones + "' --out '" + plain.string() + "'");
  REQUIRE(p.exit_status == 0);
  CHECK_FALSE(nlohmann::json::parse(read_text(plain / "summary.json")).contains("sensors"));
  CHECK_THAT(p.stdout_text, !Catch::Contains("sensor      "));
}
