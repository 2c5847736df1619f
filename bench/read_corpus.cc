// Reads FOON files and does nothing else, so that the scale report can time the readers
// on their own:  foon-read FILE...   (prints the number of units read)

#include <iostream>

#include "foon/diagnostics.h"
#include "foon/formats.h"

int main(int argc, char** argv) {
  std::size_t units = 0, errors = 0;
  for (int i = 1; i < argc; ++i) {
    const foon::ReadResult read = foon::read_file(argv[i]);
    units += read.foon.unit_count();
    errors += foon::count_errors(read.diagnostics);
  }
  std::cout << units << " units read\n";
  return errors == 0 ? 0 : 3;
}
