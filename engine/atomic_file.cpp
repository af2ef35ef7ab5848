#include "cosim/engine/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>
#include <utility>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  return temporary;
}

// The iostreams report failure only as a state bit; the cause is in errno, when the
// library set it.
[[noreturn]] void throw_stream_error(const std::filesystem::path& path, const char* step,
                                     const std::filesystem::path& temporary, int error_number) {
  const std::string cause =
      error_number != 0 ? std::generic_category().message(error_number) : "I/O error";
  throw Error("cannot write " + path.string() + ": " + step + " " + temporary.string() +
              " failed: " + cause);
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), temporary_path_(temporary_path_for(path_)) {
  errno = 0;
  stream_.open(temporary_path_, std::ios::out | std::ios::binary | std::ios::trunc);
  if (!stream_) throw_stream_error(path_, "creating", temporary_path_, errno);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.close();
  std::error_code ignored;  // a destructor must not throw; a leftover temporary is harmless
  std::filesystem::remove(temporary_path_, ignored);
}

void AtomicFile::commit() {
  if (committed_) throw Error("AtomicFile::commit called twice for " + path_.string());
  errno = 0;
  stream_.flush();
  if (!stream_) throw_stream_error(path_, "writing", temporary_path_, errno);
  stream_.close();
  if (!stream_) throw_stream_error(path_, "closing", temporary_path_, errno);
  std::error_code error;
  std::filesystem::rename(temporary_path_, path_, error);
  if (error)
    throw Error("cannot write " + path_.string() + ": renaming " + temporary_path_.string() +
                " onto it failed: " + error.message());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

}  // namespace cosim
