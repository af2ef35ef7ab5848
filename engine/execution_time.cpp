#include "cosim/engine/execution_time.hpp"

namespace cosim {

const char* overrun_policy_name(OverrunPolicy policy) {
  return policy == OverrunPolicy::skip ? "skip" : "delay";
}

}  // namespace cosim
