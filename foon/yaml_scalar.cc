#include "foon/yaml_scalar.h"

#include <set>

#include "foon/label_rule.h"
#include "foon/text_util.h"

namespace foon {

std::string yaml_scalar(const std::string& text) {
  static const std::set<std::string> words = {"y", "n", "yes", "no", "on", "off", "true", "false", "null", "~"};
  bool plain = !text.empty() && text == std::string(trim(text)) && !words.count(to_lower(text)) &&
               text.find_first_of(":#{}[],&*!|>'\"%@`\t\\") == std::string::npos &&
               text.find_first_not_of("0123456789.+-eE") != std::string::npos && text.front() != '-' &&
               text.front() != '?';
  if (plain) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    if (c == '\t') {
      quoted += "\\t";
      continue;
    }
    quoted += c;
  }
  return quoted + "\"";
}

std::string yaml_comment_text(const std::string& text) {
  std::string out;
  std::string_view rest = text;
  while (const auto fault = find_char_fault(rest, /*tabs_allowed=*/false)) {
    out.append(rest.substr(0, fault->offset));
    out += '?';
    // Skip the whole character: its lead byte tells how long it is.
    const auto lead = static_cast<unsigned char>(rest[fault->offset]);
    std::size_t length = 1;
    if (fault->valid_utf8) length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 1;
    rest.remove_prefix(std::min(rest.size(), fault->offset + length));
  }
  out.append(rest);
  return out;
}

}  // namespace foon
