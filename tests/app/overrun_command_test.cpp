// `cosim run` on scenarios/antenna/task_overrun.yaml: what the terminal summary and
// summary.json say about the computations that overran, against the ticks the run has
// (5 s at T = 0.05 s: 101, each run as a job or skipped), and nothing about overruns in a
// scenario without an execution time.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cosim_command.hpp"
#include "tests/temp_dir.hpp"

using cosim::test::read_text;
using cosim::test::run_cosim;
using cosim::test::TempDir;

namespace {

const std::string kOverrun = COSIM_SOURCE_DIR "/scenarios/antenna/task_overrun.yaml";
const std::string kHolds = COSIM_SOURCE_DIR "/scenarios/antenna/hold_comparison.yaml";

}  // namespace

TEST_CASE("cosim run reports each timed controller's jobs, overruns and skipped ticks",
          "[exe][overrun]") {
  const TempDir dir;
  const auto out = dir.path() / "out";
  const auto o = run_cosim(dir, "run '" + kOverrun + "' --out '" + out.string() + "'");
  REQUIRE(o.exit_status == 0);
  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  REQUIRE(summary["overruns"].size() == 1);
  const nlohmann::json& timing = summary["overruns"][0];
  CHECK(timing["controller"] == "");
  CHECK(timing["overrun"] == "skip");
  const long jobs = timing["jobs"], overruns = timing["overruns"], skipped = timing["skipped"];
  CHECK(jobs + skipped == 101);
  CHECK(overruns > 0);
  CHECK(timing["late_starts"] == 0);
  CHECK(summary["controller"]["execution"]["max"] == 0.07);
  CHECK_THAT(o.stdout_text,
             Catch::Contains("timing      controller (overrun: skip): " + std::to_string(jobs) +
                             " jobs, " + std::to_string(overruns) + " overran their period, " +
                             std::to_string(skipped) + " ticks skipped\n"));

  const auto late = dir.path() / "late";
  const auto d = run_cosim(dir, "run '" + kOverrun + "' --set controller.execution.overrun=delay " +
                                    "--out '" + late.string() + "'");
  REQUIRE(d.exit_status == 0);
  const nlohmann::json delayed = nlohmann::json::parse(read_text(late / "summary.json"));
  CHECK(delayed["overruns"][0]["jobs"] == 101);  // none skipped: the late ones catch up
  CHECK_THAT(d.stdout_text, Catch::Contains(" started late\n"));

  const auto plain = dir.path() / "plain";
  const auto p = run_cosim(dir, "run '" + kHolds + "' --out '" + plain.string() + "'");
  REQUIRE(p.exit_status == 0);
  CHECK(!nlohmann::json::parse(read_text(plain / "summary.json")).contains("overruns"));
  CHECK_THAT(p.stdout_text, !Catch::Contains("timing"));
}
