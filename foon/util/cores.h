#pragma once
/// How many cores this process may run on: the default number of threads of the tools'
/// -j (a process limited by `taskset` or a container's CPU set gets what it may use).

#include <cstddef>

namespace foon {

/// The most threads a tool's -j takes.
inline constexpr std::size_t most_threads = 256;

/// The cores in this process's CPU affinity mask; at least 1, at most most_threads.
std::size_t available_cores();

}  // namespace foon
