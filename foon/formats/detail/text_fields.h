#pragma once
/// The fields of one FOON text line, split in one pass (the text reader's).

#include <cstddef>
#include <string_view>
#include <vector>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "foon/util/text_util.h"

namespace foon::detail {

/// The fields of a tab-separated line, with the 1-based column where each starts. Views
/// into the line: reading a line allocates nothing.
struct Fields {
  std::vector<std::string_view> text;
  std::vector<std::size_t> column;
  std::vector<std::size_t> tabs;  // where scan() found them

  /// One pass over the line: where its tabs are, and where the first byte is that is not
  /// printable ASCII (npos: none; from there find_text_fault says whether it is a fault).
  std::size_t scan(std::string_view line) {
    tabs.clear();
    std::size_t special = std::string_view::npos;
    std::size_t i = 0;
#ifdef __SSE2__
    // 16 bytes at a time: a signed compare below 0x20 also takes every byte from 0x80 on.
    const __m128i space = _mm_set1_epi8(0x20), tab = _mm_set1_epi8('\t'), del = _mm_set1_epi8(0x7F);
    for (; i + 16 <= line.size(); i += 16) {
      const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(line.data() + i));
      const auto below = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmplt_epi8(bytes, space)));
      const auto tabs_here = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(bytes, tab)));
      const auto odd = (below & ~tabs_here) | static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(bytes, del)));
      for (unsigned bits = tabs_here; bits != 0; bits &= bits - 1)
        tabs.push_back(i + static_cast<std::size_t>(__builtin_ctz(bits)));
      if (odd != 0 && special == std::string_view::npos) special = i + static_cast<std::size_t>(__builtin_ctz(odd));
    }
#endif
    for (; i < line.size(); ++i) {
      const auto byte = static_cast<unsigned char>(line[i]);
      if (static_cast<unsigned>(byte - 0x20) < 0x5Fu) continue;
      if (byte == '\t') {
        tabs.push_back(i);
      } else if (special == std::string_view::npos) {
        special = i;
      }
    }
    return special;
  }

  /// Splits the line last given to scan().
  void split_line(std::string_view line) {
    text.clear();
    column.clear();
    std::size_t start = 0;
    for (const std::size_t tab : tabs) {
      text.push_back(line.substr(start, tab - start));
      column.push_back(start + 1);
      start = tab + 1;
    }
    text.push_back(line.substr(start));
    column.push_back(start + 1);
    // Trailing tabs and blanks are not fields; the field that is then last ends the line,
    // so it loses its carriage returns as the line did.
    while (text.size() > 1 && trim(text.back()).empty()) {
      text.pop_back();
      column.pop_back();
    }
    while (!text.back().empty() && text.back().back() == '\r') text.back().remove_suffix(1);
  }
  std::size_t size() const {
    return text.size();
  }
};

}  // namespace foon::detail
