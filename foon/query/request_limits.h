#pragma once
/// The largest values a retrieval request's numbers take (foon-retrieve's --max-depth,
/// --assist and --time-limit, Python's retrieve() arguments alike): far past any use, and
/// small enough that a depth, a count of steps or a clock never overflows.

#include <cstddef>

namespace foon::retrieve {

inline constexpr std::size_t most_depth = 1000000;
inline constexpr std::size_t most_assists = 1000000;
inline constexpr double most_seconds = 1e6;
/// The seconds a goal may take by each method unless the request says otherwise: on the
/// lab's 111 videos, optimal proves every tree in a quarter of a second or less; the limit
/// bounds a search on a far larger FOON, which would keep a run waiting without a word
/// (docs/retrieval.md).
inline constexpr double default_time_limit = 10;

}  // namespace foon::retrieve
