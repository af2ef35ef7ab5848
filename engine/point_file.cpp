#include "cosim/engine/point_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "cosim/core/error.hpp"

namespace cosim {
namespace {

constexpr std::size_t kBufferPoints = 8192;  // 256 KiB

[[noreturn]] void fail(const char* what) {
  throw Error(std::string("the run's temporary point file: ") + what + ": " + std::strerror(errno));
}

// An unnamed file, gone when closed, in the temporary directory the user chose (TMPDIR,
// which std::tmpfile ignores): O_TMPFILE where the file system has it, else a named file
// unlinked at once. nullptr, with errno set, when it cannot be made.
std::FILE* unnamed_temporary_file() {
  std::error_code error;
  const std::string dir = std::filesystem::temp_directory_path(error).string();
  if (error) {
    errno = error.value();
    return nullptr;
  }
  int fd = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd < 0) {
    std::string name = dir + "/cosim-points-XXXXXX";
    fd = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd < 0) return nullptr;
    ::unlink(name.c_str());
  }
  std::FILE* f = ::fdopen(fd, "w+b");
  if (f == nullptr) ::close(fd);
  return f;
}

}  // namespace

void PointFile::begin(const std::vector<std::string>&) {
  buffer_.reserve(kBufferPoints);
  buffer_.clear();
  size_ = 0;
  if (file_ && std::fseek(file_.get(), 0, SEEK_SET) != 0) fail("cannot rewind it");
}

void PointFile::record(const TraceRow& row) {
  const OutputPoint p{row.t_s, row.r, row.y, row.u};
  if (size_ == 0) first_ = p;
  last_ = p;
  ++size_;
  buffer_.push_back(p);
  if (buffer_.size() == kBufferPoints) write_buffer();
}

void PointFile::write_buffer() const {
  if (buffer_.empty()) return;
  if (!file_) {
    // Made when the first buffer is full: a run of fewer points never touches the disk.
    file_.reset(unnamed_temporary_file());
    if (!file_) fail("cannot create it in the temporary directory (TMPDIR)");
  }
  if (std::fwrite(buffer_.data(), sizeof(OutputPoint), buffer_.size(), file_.get()) !=
      buffer_.size()) {
    fail("cannot write to it");
  }
  buffer_.clear();
}

void PointFile::scan(const Visit& visit) const {
  if (size_ == buffer_.size()) {
    visit(std::span<const OutputPoint>(buffer_.data(), buffer_.size()));  // none in the file
    return;
  }
  write_buffer();
  std::FILE* f = file_.get();
  if (std::fflush(f) != 0 || std::fseek(f, 0, SEEK_SET) != 0) fail("cannot read it");
  buffer_.resize(kBufferPoints);
  std::size_t left = size_;
  while (left > 0) {
    const std::size_t n = std::min(left, kBufferPoints);
    if (std::fread(buffer_.data(), sizeof(OutputPoint), n, f) != n) fail("cannot read it");
    visit(std::span<const OutputPoint>(buffer_.data(), n));
    left -= n;
  }
  buffer_.clear();
  // Appending after a scan (a run recorded in parts) continues at the end.
  if (std::fseek(f, 0, SEEK_END) != 0) fail("cannot seek in it");
}

}  // namespace cosim
