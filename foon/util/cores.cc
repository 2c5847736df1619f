#include "foon/util/cores.h"

#include <sched.h>

#include <algorithm>
#include <thread>

namespace foon {

std::size_t available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    const int count = CPU_COUNT(&set);
    if (count > 0) return std::min(static_cast<std::size_t>(count), most_threads);
  }
  const unsigned reported = std::thread::hardware_concurrency();
  return std::clamp<std::size_t>(reported, 1, most_threads);
}

}  // namespace foon
