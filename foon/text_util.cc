#include "foon/text_util.h"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace foon {

namespace {
bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}
}  // namespace

std::string_view rtrim(std::string_view text) {
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  return text;
}

std::string_view trim(std::string_view text) {
  text = rtrim(text);
  while (!text.empty() && is_blank(text.front())) text.remove_prefix(1);
  return text;
}

std::string to_lower(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

std::string collapse_blanks(std::string_view text) {
  std::string result;
  bool in_blank = false;
  for (char c : trim(text)) {
    if (is_blank(c)) {
      in_blank = true;
      continue;
    }
    if (in_blank) result += ' ';
    in_blank = false;
    result += c;
  }
  return result;
}

std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto end = text.find(separator, start);
    if (end == std::string_view::npos) {
      parts.emplace_back(text.substr(start));
      return parts;
    }
    parts.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
}

std::string join(const std::vector<std::string>& parts, std::string_view separator) {
  std::string joined;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) joined += separator;
    joined += parts[i];
  }
  return joined;
}

std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit) {
  const std::size_t length_gap = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
  if (length_gap > limit) return limit + 1;
  // Rows reused from call to call: the merger compares many label pairs.
  thread_local std::vector<std::size_t> previous, current;
  previous.resize(b.size() + 1);
  current.resize(b.size() + 1);
  std::iota(previous.begin(), previous.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    std::size_t row_minimum = current[0];
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
      row_minimum = std::min(row_minimum, current[j]);
    }
    if (row_minimum > limit) return limit + 1;
    std::swap(previous, current);
  }
  return std::min(previous[b.size()], limit + 1);
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
  std::string best;
  std::size_t best_distance = limit + 1;
  for (const auto& candidate : candidates) {
    const auto distance = edit_distance(word, candidate, limit);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

namespace {

/// The length of the UTF-8 sequence starting at text[i], or 0 when it is not valid
/// (overlong forms, surrogates and code points past U+10FFFF included).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

}  // namespace

std::string hex_byte(unsigned char byte) {
  static const char digits[] = "0123456789ABCDEF";
  return std::string("0x") + digits[byte >> 4] + digits[byte & 0xF];
}

std::optional<TextFault> find_text_fault(std::string_view line) {
  // Nearly every line is printable ASCII and tabs: that is checked first, byte by byte
  // with nothing else to do; the rest of the line from the first other byte on is read
  // as UTF-8.
  std::size_t start = 0;
  while (start < line.size()) {
    const auto byte = static_cast<unsigned char>(line[start]);
    if (static_cast<unsigned>(byte - 0x20) >= 0x5Fu && byte != '\t') break;
    ++start;
  }
  for (std::size_t i = start; i < line.size();) {
    const auto byte = static_cast<unsigned char>(line[i]);
    if (byte < 0x80) {
      if (byte == '\r') return TextFault{i, "carriage return inside a line (old Mac line ends? use LF or CR LF)"};
      if ((byte < 0x20 && byte != '\t') || byte == 0x7F) {
        return TextFault{i, "control character " + hex_byte(byte) + " in the text (is this a binary file?)"};
      }
      ++i;
      continue;
    }
    const std::size_t length = utf8_sequence_length(line, i);
    if (length == 0) return TextFault{i, "byte " + hex_byte(byte) + " is not valid UTF-8 (the file must be UTF-8)"};
    i += length;
  }
  return std::nullopt;
}

std::optional<std::string> field_fault(std::string_view value, bool tabs_allowed) {
  const auto fault = find_text_fault(value);
  const auto tab = tabs_allowed ? std::string_view::npos : value.find('\t');
  if (tab != std::string_view::npos && (!fault || tab < fault->offset)) return "holds a tab (FOON text cannot hold it)";
  if (!fault) return std::nullopt;
  const auto byte = static_cast<unsigned char>(value[fault->offset]);
  if (byte == '\n' || byte == '\r') return "holds a line break (FOON text cannot hold it)";
  if (byte < 0x80) return "holds the control character " + hex_byte(byte) + " (FOON text cannot hold it)";
  return "holds byte " + hex_byte(byte) + ", which is not valid UTF-8";
}

}  // namespace foon
