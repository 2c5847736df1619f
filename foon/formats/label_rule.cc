#include "foon/formats/label_rule.h"

#include <algorithm>
#include <array>
#include <utility>

namespace foon {

namespace {

// The short names of the control characters, as Unicode's aliases give them.
constexpr std::array<const char*, 32> c0_names = {
    "NUL", "SOH", "STX", "ETX", "EOT", "ENQ", "ACK", "BEL", "BS",  "HT", "LF",  "VT",  "FF", "CR", "SO", "SI",
    "DLE", "DC1", "DC2", "DC3", "DC4", "NAK", "SYN", "ETB", "CAN", "EM", "SUB", "ESC", "FS", "GS", "RS", "US"};
constexpr std::array<const char*, 32> c1_names = {
    "PAD", "HOP", "BPH", "NBH", "IND", "NEL", "SSA", "ESA", "HTS", "HTJ", "VTS", "PLD", "PLU", "RI",  "SS2", "SS3",
    "DCS", "PU1", "PU2", "STS", "CCH", "MW",  "SPA", "EPA", "SOS", "SGC", "SCI", "CSI", "ST",  "OSC", "PM",  "APC"};

// Unicode 15.1's general category Cf, as ranges of code points.
constexpr std::array<std::pair<char32_t, char32_t>, 21> format_characters = {{
    {0xAD, 0xAD},       {0x600, 0x605},     {0x61C, 0x61C},     {0x6DD, 0x6DD},     {0x70F, 0x70F},
    {0x890, 0x891},     {0x8E2, 0x8E2},     {0x180E, 0x180E},   {0x200B, 0x200F},   {0x202A, 0x202E},
    {0x2060, 0x2064},   {0x2066, 0x206F},   {0xFEFF, 0xFEFF},   {0xFFF9, 0xFFFB},   {0x110BD, 0x110BD},
    {0x110CD, 0x110CD}, {0x13430, 0x1343F}, {0x1BCA0, 0x1BCA3}, {0x1D173, 0x1D17A}, {0xE0001, 0xE0001},
    {0xE0020, 0xE007F},
}};

/// The names of the format characters most likely to be met in a label.
const char* format_character_name(char32_t code_point) {
  switch (code_point) {
    case 0xAD:
      return "SOFT HYPHEN";
    case 0x200B:
      return "ZERO WIDTH SPACE";
    case 0x200C:
      return "ZERO WIDTH NON-JOINER";
    case 0x200D:
      return "ZERO WIDTH JOINER";
    case 0x200E:
      return "LEFT-TO-RIGHT MARK";
    case 0x200F:
      return "RIGHT-TO-LEFT MARK";
    case 0x2060:
      return "WORD JOINER";
    case 0xFEFF:
      return "ZERO WIDTH NO-BREAK SPACE, the byte order mark";
    default:
      return nullptr;
  }
}

bool is_format_character(char32_t code_point) {
  const auto after = std::upper_bound(format_characters.begin(), format_characters.end(), code_point,
                                      [](char32_t c, const auto& range) { return c < range.first; });
  return after != format_characters.begin() && code_point <= std::prev(after)->second;
}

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

char32_t decode_utf8(std::string_view text, std::size_t i, std::size_t length) {
  static constexpr unsigned char lead_bits[] = {0, 0x7F, 0x1F, 0x0F, 0x07};
  char32_t code_point = static_cast<unsigned char>(text[i]) & lead_bits[length];
  for (std::size_t k = 1; k < length; ++k)
    code_point = (code_point << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
  return code_point;
}

}  // namespace

std::string hex_byte(unsigned char byte) {
  static const char digits[] = "0123456789ABCDEF";
  return std::string("0x") + digits[byte >> 4] + digits[byte & 0xF];
}

std::string code_point_text(char32_t code_point) {
  static const char digits[] = "0123456789ABCDEF";
  std::string hex;
  for (char32_t rest = code_point; rest != 0 || hex.size() < 4; rest >>= 4) hex.insert(hex.begin(), digits[rest & 0xF]);
  return "U+" + hex;
}

std::optional<std::string> refused_code_point(char32_t code_point) {
  const std::string code = code_point_text(code_point);
  if (code_point < 0x20) return "control character " + code + " (" + c0_names[code_point] + ")";
  if (code_point == 0x7F) return "control character " + code + " (DEL)";
  if (code_point >= 0x80 && code_point <= 0x9F)
    return "control character " + code + " (" + c1_names[code_point - 0x80] + ")";
  if (code_point == 0x2028) return "line separator " + code;
  if (code_point == 0x2029) return "paragraph separator " + code;
  // Noncharacters are Unicode's for a program's own use, never for interchange; YAML may
  // not hold U+FFFE and U+FFFF.
  if ((code_point >= 0xFDD0 && code_point <= 0xFDEF) || (code_point & 0xFFFE) == 0xFFFE) return "noncharacter " + code;
  if (is_format_character(code_point)) {
    const char* name = format_character_name(code_point);
    return "invisible format character " + code + (name ? std::string(" (") + name + ")" : "");
  }
  return std::nullopt;
}

std::optional<CharFault> find_char_fault(std::string_view text, bool tabs_allowed) {
  std::size_t character = 0;
  // Nearly every label is printable ASCII: that is checked first, byte by byte with
  // nothing else to do; the rest of the text from the first other byte on is decoded.
  std::size_t i = 0;
  while (i < text.size() && static_cast<unsigned>(static_cast<unsigned char>(text[i]) - 0x20) < 0x5Fu) ++i;
  character = i;
  while (i < text.size()) {
    ++character;
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80) {
      if (!(byte == '\t' && tabs_allowed)) {
        if (auto what = refused_code_point(byte)) return CharFault{i, character, byte, true, std::move(*what)};
      }
      ++i;
      continue;
    }
    const std::size_t length = utf8_sequence_length(text, i);
    if (length == 0) return CharFault{i, character, byte, false, "byte " + hex_byte(byte)};
    const char32_t code_point = decode_utf8(text, i, length);
    if (auto what = refused_code_point(code_point)) return CharFault{i, character, code_point, true, std::move(*what)};
    i += length;
  }
  return std::nullopt;
}

std::optional<TextFault> find_text_fault(std::string_view line) {
  auto fault = find_char_fault(line, true);
  if (!fault) return std::nullopt;
  if (!fault->valid_utf8) return TextFault{fault->offset, fault->what + " is not valid UTF-8 (the file must be UTF-8)"};
  if (fault->code_point == '\r') {
    return TextFault{fault->offset, "carriage return inside a line (old Mac line ends? use LF or CR LF)"};
  }
  if (fault->code_point < 0x20 || fault->code_point == 0x7F) {
    return TextFault{fault->offset, fault->what + " in the text (is this a binary file?)"};
  }
  return TextFault{fault->offset, fault->what + " in the text, which no label may hold"};
}

std::optional<Diagnostic> text_line_error(const std::string& file, std::size_t line_number, std::string_view line) {
  const auto fault = find_text_fault(line);
  if (!fault) return std::nullopt;
  return Diagnostic{file, line_number, fault->offset + 1, Severity::error, fault->what};
}

std::optional<std::string> field_fault(std::string_view value, bool tabs_allowed) {
  const auto fault = find_char_fault(value, tabs_allowed);
  if (!fault) return std::nullopt;
  if (!fault->valid_utf8) return "holds " + fault->what + ", which is not valid UTF-8";
  if (fault->code_point == '\t') return "holds a tab (FOON text cannot hold it)";
  if (fault->code_point == '\n' || fault->code_point == '\r') return "holds a line break (FOON text cannot hold it)";
  return "holds the " + fault->what + " at character " + std::to_string(fault->character) + ", which no label may hold";
}

}  // namespace foon
