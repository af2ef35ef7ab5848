#include "cosim/analysis/work_queue.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include "cosim/core/stop_request.hpp"

namespace cosim {

void run_work_queue(std::size_t count, unsigned threads,
                    const std::function<void(std::size_t)>& work,
                    const std::function<void()>& item_done) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        throw_if_stop_requested(std::nullopt);  // a stop request: no item is started after it
        work(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
      if (item_done) item_done();
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(count, 1)));
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace cosim
