// Reads FOON files and does nothing else, so that the scale report can time the readers
// on their own:  foon-read [--memory] [--no-index] FILE...   (prints the number of units
// read; with --memory, what the compact form of each file holds and its bytes a unit;
// with --no-index, the text alone is read, the index not built)

#include <algorithm>
#include <cstring>
#include <iostream>

#include "foon/formats/formats.h"
#include "foon/util/diagnostics.h"

int main(int argc, char** argv) {
  std::size_t units = 0, errors = 0;
  bool memory = false;
  foon::Indexing indexing = foon::Indexing::build;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--memory") == 0) {
      memory = true;
      continue;
    }
    if (std::strcmp(argv[i], "--no-index") == 0) {
      indexing = foon::Indexing::skip;
      continue;
    }
    const foon::ReadResult read = foon::read_file(argv[i], foon::ObjectModel::level3, {}, indexing);
    units += read.foon.unit_count();
    errors += foon::count_errors(read.diagnostics);
    if (memory) {
      const foon::Foon& f = read.foon;
      if (f.object_count() > 0) (void)f.producers(0);  // the index too
      const auto count = static_cast<double>(std::max<std::size_t>(f.unit_count(), 1));
      std::cout << argv[i] << ": " << f.unit_count() << " units, " << f.node_count() << " object nodes, "
                << f.labels().size() << " labels; " << f.memory_bytes(false) << " bytes, "
                << static_cast<double>(f.memory_bytes(false)) / count << " a unit ("
                << static_cast<double>(f.memory_bytes(true)) / count << " with the lines of every node)\n";
    }
  }
  std::cout << units << " units read\n";
  return errors == 0 ? 0 : 3;
}
