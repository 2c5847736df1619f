// libFuzzer target: kitchens and goals, in JSON and in YAML.
#include <cstdint>
#include <string_view>

#include "foon/formats/kitchen.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<foon::Diagnostic> diagnostics;
  (void)foon::read_object_list_text(text, "fuzz.json", false, diagnostics);
  (void)foon::read_object_list_text(text, "fuzz.yaml", true, diagnostics);
  (void)foon::read_goal_list_text(text, "fuzz.json", false, diagnostics);
  (void)foon::read_goal_list_text(text, "fuzz.yaml", true, diagnostics);
  return 0;
}
