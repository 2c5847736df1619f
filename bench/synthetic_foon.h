#pragma once
/// Synthetic FOON subgraphs for benchmarks: videos of cooking steps over a shared
/// vocabulary, so that objects recur across videos and some units are duplicates, as in
/// the public data (about 4% of its units are).

#include <cstddef>
#include <string>
#include <vector>

namespace foon::bench {

struct SyntheticVideo {
  std::string name;
  std::string text;  ///< id-less dialect
};

/// Videos holding `units` functional units in all, 20 a video, from a fixed seed.
std::vector<SyntheticVideo> synthetic_videos(std::size_t units, unsigned seed = 42);

}  // namespace foon::bench
