// Writes a synthetic FOON corpus for scale measurements:
//   foon-synthetic UNITS FOLDER     (one id-less subgraph file a video, 20 units each)

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "synthetic_foon.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: foon-synthetic UNITS FOLDER\n";
    return 2;
  }
  const std::size_t units = std::stoul(argv[1]);
  const std::filesystem::path folder = argv[2];
  std::filesystem::create_directories(folder);
  for (const auto& video : foon::bench::synthetic_videos(units)) {
    std::ofstream(folder / video.name, std::ios::binary) << video.text;
  }
  return 0;
}
