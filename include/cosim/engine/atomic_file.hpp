// Output files that appear complete or not at all. Content goes to a temporary next to
// the destination (same directory, so the same file system) and is renamed onto it in
// one step, which POSIX makes atomic: a reader, or a run that died half-way, never sees a
// truncated file. Atomicity only; there is no fsync, so a power cut may still lose the
// newest file.
#pragma once

#include <filesystem>
#include <fstream>
#include <string_view>

namespace cosim {

class AtomicFile {
 public:
  // Opens path + ".tmp-<pid>" for writing; throws Error naming it and the system error
  // if that fails (for instance when the directory does not exist).
  explicit AtomicFile(std::filesystem::path path);
  // Removes the temporary unless commit() succeeded; the destination is left untouched.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return stream_; }
  const std::filesystem::path& path() const { return path_; }
  // For a library that writes a file only by name (matio): it writes the temporary,
  // and must have closed it before commit(). Nothing is written through stream() then.
  const std::filesystem::path& temporary_path() const { return temporary_path_; }

  // Flushes, checks that every write succeeded, closes and renames the temporary onto
  // path(), replacing any file there. Throws Error naming the path and the system error
  // on failure (the temporary is then still removed by the destructor). Call once.
  void commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path temporary_path_;
  std::ofstream stream_;
  bool committed_ = false;
};

// Writes content to path through an AtomicFile.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace cosim
