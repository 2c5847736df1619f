#pragma once
/// The one rule for the characters a label may hold, used by every reader and writer.
///
/// A label (and every other field of a FOON: states, motions, times, comments, kitchen and
/// goal lists, index and labels files) is UTF-8 text that holds none of:
///   - a control character (Unicode general category Cc: C0, DEL and C1, U+0080–U+009F);
///     a comment alone may hold a tab ("# Source:\t<url>");
///   - a line or paragraph separator (Zl U+2028, Zp U+2029): YAML, and Python's
///     str.splitlines(), read them as line breaks;
///   - an invisible format character (Cf: U+200B ZERO WIDTH SPACE, U+FEFF, U+00AD SOFT
///     HYPHEN, bidirectional controls, ...): a label holding one looks exactly like another
///     label and is not, and no reconciliation would catch it. A byte order mark at the very
///     start of a file is not part of any label and stays allowed there;
///   - a noncharacter (U+FDD0–U+FDEF, U+FFFE and U+FFFF of every plane): Unicode keeps them
///     for a program's own use, and YAML may not hold them.
/// Invalid UTF-8 (overlong forms and surrogates included) is refused too.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "foon/util/diagnostics.h"

namespace foon {

/// Why a code point may not be in a label ("control character U+0085 (NEL)"), or nullopt
/// when it may.
std::optional<std::string> refused_code_point(char32_t code_point);

/// The first character of text that the rule refuses.
struct CharFault {
  std::size_t offset;     ///< of its first byte
  std::size_t character;  ///< 1-based: which character of text it is
  char32_t code_point;    ///< the code point, or the bad byte when the UTF-8 is invalid
  bool valid_utf8;        ///< false: the bytes at offset are not UTF-8
  std::string what;       ///< "control character U+0085 (NEL)", "byte 0xFF" when not UTF-8
};
/// Tabs are allowed when tabs_allowed (the separators of a text line, a comment); line
/// feeds never are.
std::optional<CharFault> find_char_fault(std::string_view text, bool tabs_allowed);

/// One line of a FOON text (or index, rates, utensils) file: where it stops being text, as
/// a sentence ("control character U+0000 (NUL) in the text (is this a binary file?)").
/// Tabs are the fields' separators and allowed.
struct TextFault {
  std::size_t offset;
  std::string what;
};
std::optional<TextFault> find_text_fault(std::string_view line);
/// The same as an error at its line and column of file (for the line-based lists: motion
/// success rates, utensils, index files).
std::optional<Diagnostic> text_line_error(const std::string& file, std::size_t line_number, std::string_view line);

/// Why a value read from JSON or YAML cannot be one field of a FOON, as the end of a
/// sentence ("holds the control character U+0085 (NEL) at character 4, which no label may
/// hold"), or nullopt when it can. Escapes ("\t", "\u0085", "\x85") let those formats hold
/// what a FOON may not. A comment may hold tabs: pass tabs_allowed for one.
std::optional<std::string> field_fault(std::string_view value, bool tabs_allowed = false);

/// "0x0F": a byte, for messages.
std::string hex_byte(unsigned char byte);
/// "U+0085".
std::string code_point_text(char32_t code_point);

}  // namespace foon
