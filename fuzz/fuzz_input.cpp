#include "fuzz/fuzz_input.hpp"

#include <unistd.h>

#include <fstream>

namespace cosim::fuzz {

std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

std::filesystem::path as_file(const std::uint8_t* data, std::size_t size,
                              const std::string& extension) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("cosim-fuzz-" + std::to_string(::getpid()) + extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace cosim::fuzz
