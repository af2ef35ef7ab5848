// Where a sweep's runs go when not on this process's threads: the ranks of an MPI job
// (app/mpi_ranks.hpp). Rank 0 deals the runs one at a time to whichever rank is free and
// writes the files; every rank has read and checked the same scenario before.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace cosim {

class SweepRanks {
 public:
  virtual ~SweepRanks() = default;
  // How many ranks the job has.
  virtual int size() const = 0;
  // Whether this process writes the results and prints (rank 0).
  virtual bool writes_results() const = 0;
  // Runs run_item(item) for every item of `items` on the other ranks; on the writer
  // item_done(item, text) receives each item's text as it arrives. Only the writer's
  // `items` count: the others run what it deals them. Returns when every item is done.
  virtual void run(const std::vector<std::size_t>& items,
                   const std::function<std::string(std::size_t)>& run_item,
                   const std::function<void(std::size_t, const std::string&)>& item_done) = 0;
  // Ends every rank at once (the writer failed where the others cannot know it).
  [[noreturn]] virtual void abort(int exit_status) = 0;
};

}  // namespace cosim
