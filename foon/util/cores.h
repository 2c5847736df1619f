#pragma once
/// How many cores this process may run on: the default number of threads of the tools'
/// -j (a process limited by `taskset` or a container's CPU set gets what it may use).

#include <cstddef>

namespace foon {

/// The cores in this process's CPU affinity mask; at least 1.
std::size_t available_cores();

}  // namespace foon
