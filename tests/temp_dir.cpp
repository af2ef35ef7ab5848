#include "tests/temp_dir.hpp"

#include <fstream>
#include <iterator>

#include <fstream>
#include <random>
#include <stdexcept>

namespace cosim::test {

TempDir::TempDir() {
  std::random_device entropy;
  std::mt19937_64 generator(entropy());
  // create_directory reports false when the name exists: draw again rather than share.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const auto candidate =
        std::filesystem::temp_directory_path() / ("cosim_test_" + std::to_string(generator()));
    if (std::filesystem::create_directory(candidate)) {
      path_ = candidate;
      return;
    }
  }
  throw std::runtime_error("cannot create a unique temporary directory");
}

TempDir::~TempDir() {
  std::error_code ignored;  // a destructor must not throw; a leftover folder is harmless
  std::filesystem::remove_all(path_, ignored);
}

std::filesystem::path TempDir::write(const std::string& name, const std::string& text) const {
  const auto file = path_ / name;
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return file;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace cosim::test
