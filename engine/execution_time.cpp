#include "cosim/engine/execution_time.hpp"

namespace cosim {

const char* overrun_policy_name(OverrunPolicy policy) {
  return policy == OverrunPolicy::skip ? "skip" : "delay";
}

SimTime ExecutionSpread::of_job(std::int64_t k) const {
  return active() ? extra.draw(k, "execution_time") : 0;
}

}  // namespace cosim
