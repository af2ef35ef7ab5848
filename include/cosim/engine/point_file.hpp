// An observer that keeps a run's output points (t, r, y, u: 32 bytes each) in an unnamed
// temporary file instead of memory, for the metrics to read once the run has ended
// (output_points.hpp): what it holds in memory is one buffer, whatever the run's length.
// The file (std::tmpfile, in the system's temporary folder), made once a buffer of 8192
// points is full, is gone when the PointFile is destroyed or the process ends, however it
// ends; a shorter run stays in the buffer.
#pragma once

#include <cstdio>
#include <memory>
#include <vector>

#include "cosim/engine/observer.hpp"
#include "cosim/engine/output_points.hpp"

namespace cosim {

class PointFile final : public Observer, public OutputPoints {
 public:
  // Empties it; record() and scan() throw Error when the file cannot be made or used.
  void begin(const std::vector<std::string>& state_names) override;
  void record(const TraceRow& row) override;

  std::size_t size() const override { return size_; }
  // Reads the file back in buffer-sized chunks (after the buffered points are written).
  void scan(const Visit& visit) const override;
  OutputPoint first() const override { return first_; }
  OutputPoint last() const override { return last_; }

 private:
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  void write_buffer() const;

  mutable std::unique_ptr<std::FILE, Close> file_;
  mutable std::vector<OutputPoint> buffer_;  // points not in the file yet; scan's chunks
  std::size_t size_ = 0;
  OutputPoint first_{}, last_{};
};

}  // namespace cosim
