// The output points read back from the temporary file and through a time window are the
// points recorded, bit for bit and in order, across the file's and the columns' chunks.
#include "cosim/engine/point_file.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/temp_dir.hpp"

using namespace cosim;

namespace {

constexpr std::size_t kPoints = 20'000;  // two buffers of 8192 and a part

double t_of(std::size_t k) { return 1e-3 * static_cast<double>(k); }

void record_points(PointFile& file, double scale, std::size_t count = kPoints) {
  file.begin({"x"});
  const double x[1] = {0.0};
  for (std::size_t k = 0; k < count; ++k) {
    const double t = t_of(k);
    TraceRow row{t, scale * std::sin(t), scale * std::cos(t), 0.0, scale * t, x, {}, k % 3 == 0};
    file.record(row);
  }
}

std::vector<OutputPoint> read_all(const OutputPoints& points) {
  std::vector<OutputPoint> all;
  for_each_point(points, [&](const OutputPoint& p) { all.push_back(p); });
  return all;
}

}  // namespace

TEST_CASE("a point file gives back every point it recorded, logged or not", "[point_file]") {
  PointFile file;
  record_points(file, 1.0);
  REQUIRE(file.size() == kPoints);
  for (int pass = 0; pass < 2; ++pass) {  // a second scan reads the same
    const std::vector<OutputPoint> all = read_all(file);
    REQUIRE(all.size() == kPoints);
    for (std::size_t k = 0; k < kPoints; ++k) {
      const double t = t_of(k);
      REQUIRE(all[k].t_s == t);
      REQUIRE(all[k].r == std::sin(t));
      REQUIRE(all[k].y == std::cos(t));
      REQUIRE(all[k].u == t);
    }
  }
  CHECK(file.first().t_s == 0.0);
  CHECK(file.last().t_s == t_of(kPoints - 1));
  // A new run empties it.
  record_points(file, 2.0);
  const std::vector<OutputPoint> again = read_all(file);
  REQUIRE(again.size() == kPoints);
  CHECK(again[kPoints - 1].y == 2.0 * std::cos(t_of(kPoints - 1)));
  // A run shorter than a buffer is read from the buffer, the longer run's file still there.
  constexpr std::size_t kShort = 100;
  for (int pass = 0; pass < 2; ++pass) {
    record_points(file, 3.0, kShort);
    const std::vector<OutputPoint> short_run = read_all(file);
    REQUIRE(short_run.size() == kShort);
    CHECK(short_run[kShort - 1].y == 3.0 * std::cos(t_of(kShort - 1)));
    CHECK(read_all(file).size() == kShort);  // a second scan too
  }
}

TEST_CASE("a window of points is the points between its times, ends included", "[point_file]") {
  std::vector<double> t, r, y, u;
  for (std::size_t k = 0; k < 1000; ++k) {
    t.push_back(t_of(k));
    r.push_back(static_cast<double>(k));
    y.push_back(-static_cast<double>(k));
    u.push_back(0.5 * static_cast<double>(k));
  }
  const ColumnPoints columns(t, r, y, u);
  // Across the columns' 256-point chunks: t from 0.1 (k = 100) to 0.7 (k = 700).
  const WindowPoints window(columns, t_of(100), t_of(700));
  REQUIRE(window.size() == 601);
  CHECK(window.first().r == 100.0);
  CHECK(window.last().r == 700.0);
  const std::vector<OutputPoint> inside = read_all(window);
  REQUIRE(inside.size() == 601);
  for (std::size_t i = 0; i < inside.size(); ++i) {
    CHECK(inside[i].t_s == t[100 + i]);
    CHECK(inside[i].y == y[100 + i]);
    CHECK(inside[i].u == u[100 + i]);
  }
  CHECK(WindowPoints(columns, 0.10005, 0.10095).size() == 0);  // between two points
}

// The file goes where TMPDIR says, as every temporary file of the run does: a folder that
// does not exist is an error that names it, and an existing one works.
TEST_CASE("the point file is made in the directory TMPDIR names", "[point_file]") {
  const char* before = std::getenv("TMPDIR");
  const std::string saved = before != nullptr ? before : "";
  const test::TempDir dir;
  const std::string missing = (dir.path() / "missing").string();
  ::setenv("TMPDIR", missing.c_str(), 1);
  PointFile file;
  CHECK_THROWS_WITH(record_points(file, 1.0), Catch::Contains("TMPDIR"));
  ::setenv("TMPDIR", dir.path().c_str(), 1);
  PointFile elsewhere;
  record_points(elsewhere, 1.0);
  CHECK(read_all(elsewhere).size() == kPoints);
  if (before != nullptr) {
    ::setenv("TMPDIR", saved.c_str(), 1);
  } else {
    ::unsetenv("TMPDIR");
  }
}
