// The work queue `cosim compare` and `cosim sweep` run their items on: `threads` workers
// each take the next item index when they finish one (dynamic dealing, so a slow item
// does not hold up the others' share), and whatever an item produces lands at its index,
// so results do not depend on the number of workers.
#pragma once

#include <cstddef>
#include <functional>

namespace cosim {

// Calls work(i) for every i < count on min(threads, count) threads (0: one per core), and
// item_done (when set) after each item, on the worker that ran it. An exception thrown by
// work(i) does not stop the other items; once all have run, the one of the lowest index
// is rethrown. After a stop request (core/stop_request.hpp) no item starts: each that was
// left throws Interrupted instead.
void run_work_queue(std::size_t count, unsigned threads,
                    const std::function<void(std::size_t)>& work,
                    const std::function<void()>& item_done = {});

}  // namespace cosim
