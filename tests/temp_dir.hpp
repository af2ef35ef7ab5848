// A fresh, uniquely named folder under the system's temporary directory for one test,
// removed with everything in it when the test ends, so tests can write small scenario
// files and output folders without touching the source tree or each other.
#pragma once

#include <filesystem>
#include <string>

namespace cosim::test {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Writes `text` to path()/name and returns the file's path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// The whole content of a file, byte for byte ("" when it cannot be read).
std::string read_text(const std::filesystem::path& file);

}  // namespace cosim::test
