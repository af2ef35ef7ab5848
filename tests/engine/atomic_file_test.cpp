#include "cosim/engine/atomic_file.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

#include "cosim/core/error.hpp"
#include "tests/temp_dir.hpp"

using namespace cosim;
namespace fs = std::filesystem;

namespace {

std::ptrdiff_t entry_count(const fs::path& dir) {
  return std::distance(fs::directory_iterator(dir), fs::directory_iterator());
}

}  // namespace

TEST_CASE("a committed AtomicFile is the file with all its content, and no temporary",
          "[atomic_file]") {
  const test::TempDir dir;
  const fs::path target = dir.path() / "out.csv";
  {
    AtomicFile file(target);
    file.stream() << "t,y\n0,1\n";
    CHECK_FALSE(fs::exists(target));  // nothing visible before commit
    file.commit();
  }
  CHECK(test::read_text(target) == "t,y\n0,1\n");
  CHECK(entry_count(dir.path()) == 1);
}

TEST_CASE("commit replaces an existing file", "[atomic_file]") {
  const test::TempDir dir;
  const fs::path target = dir.path() / "out.txt";
  write_file_atomically(target, "old content that is longer");
  write_file_atomically(target, std::string("new\0bytes", 9));
  CHECK(test::read_text(target) == std::string("new\0bytes", 9));
}

TEST_CASE("an AtomicFile that is not committed leaves neither file nor temporary",
          "[atomic_file]") {
  const test::TempDir dir;
  {
    AtomicFile file(dir.path() / "out.csv");
    file.stream() << "half a file";
  }
  CHECK(entry_count(dir.path()) == 0);
}

TEST_CASE("an uncommitted AtomicFile leaves an existing file untouched", "[atomic_file]") {
  const test::TempDir dir;
  const fs::path target = dir.path() / "out.csv";
  write_file_atomically(target, "previous run");
  {
    AtomicFile file(target);
    file.stream() << "aborted run";
  }
  CHECK(test::read_text(target) == "previous run");
}

TEST_CASE("writing into a missing directory throws with the path and the cause", "[atomic_file]") {
  const test::TempDir dir;
  const fs::path target = dir.path() / "missing" / "out.csv";
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(write_file_atomically(target, "x"), Contains(target.string()));
  CHECK_THROWS_WITH(AtomicFile(target), Contains(std::generic_category().message(ENOENT)));
  CHECK_THROWS_AS(AtomicFile(target), Error);
  CHECK_FALSE(fs::exists(target.parent_path()));
}

TEST_CASE("a failed rename throws with the path and removes the temporary", "[atomic_file]") {
  const test::TempDir dir;
  const fs::path target = dir.path() / "taken";
  fs::create_directories(target / "not empty");  // a file cannot replace a non-empty directory
  {
    AtomicFile file(target);
    file.stream() << "x";
    using Catch::Matchers::Contains;
    CHECK_THROWS_WITH(file.commit(), Contains(target.string()));
  }
  CHECK(entry_count(dir.path()) == 1);
  CHECK(fs::is_directory(target / "not empty"));
}
