// libFuzzer target: the annotation reader and validator; a valid annotation becomes a
// subgraph, and its import (YAML written by libyaml's emitter) reads back as an annotation
// of the same subgraph.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "foon/annotation/annotation.h"
#include "foon/annotation/importer.h"
#include "foon/formats/writers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto result = foon::annotate::read_annotation(text, "fuzz.yaml");
  if (!result.annotation) return 0;
  const foon::Foon subgraph = foon::annotate::to_subgraph(*result.annotation);
  const std::string text_before = foon::write_foon(subgraph, foon::Format::idless);
  std::vector<foon::Diagnostic> diagnostics;
  const std::string yaml = foon::annotate::to_annotation_yaml(subgraph, "fuzz", "fuzz.txt", diagnostics);
  const auto again = foon::annotate::read_annotation(yaml, "again.yaml");
  if (!again.annotation) std::abort();
  if (foon::write_foon(foon::annotate::to_subgraph(*again.annotation), foon::Format::idless) != text_before)
    std::abort();
  return 0;
}
