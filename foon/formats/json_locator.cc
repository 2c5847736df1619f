#include "foon/formats/detail/json_locator.h"

#include <algorithm>

namespace foon {

namespace {
constexpr std::uint64_t fnv_offset_basis = 0xcbf29ce484222325ULL;
}  // namespace

TextPosition position_of_offset(std::string_view text, std::size_t offset) {
  TextPosition position;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++position.line;
      position.column = 1;
    } else {
      ++position.column;
    }
  }
  return position;
}

Diagnostic json_syntax_error(std::string_view text, const std::string& file, std::size_t byte,
                             const std::string& what) {
  const auto at = position_of_offset(text, byte == 0 ? 0 : byte - 1);
  std::string message = what;
  const auto column = message.find("column");
  const auto colon = column == std::string::npos ? std::string::npos : message.find(": ", column);
  if (colon != std::string::npos) {
    message = message.substr(colon + 2);
  } else if (message.rfind("[json.exception.", 0) == 0 && message.find("] ") != std::string::npos) {
    message = message.substr(message.find("] ") + 2);  // "[json.exception.out_of_range.406] number overflow ..."
  }
  // The parser quotes what it read ("number overflow parsing '1000...'"): a long quote
  // would hide the sentence.
  constexpr std::size_t longest_quote = 40;
  if (const auto open = message.find('\''); open != std::string::npos) {
    const auto close = message.find('\'', open + 1);
    if (close != std::string::npos && close - open - 1 > longest_quote) {
      message = message.substr(0, open + 1 + longest_quote) + "..." + message.substr(close);
    }
  }
  return {file, at.line, at.column, Severity::error, "invalid JSON: " + message};
}

JsonLocator::JsonLocator(std::string_view text) : text_(text) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
  offsets_.reserve(text_.size() / 16);  // about one value in every 16 bytes of a FOON's JSON
  skip_blanks();
  if (at_ < text_.size()) scan_value(extend(fnv_offset_basis, ""), 0);
  // Sorted once, searched by halving: cheaper than a hash table of millions of nodes. The
  // sort is stable, so a pointer written twice finds its first place.
  std::stable_sort(offsets_.begin(), offsets_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

JsonLocator::PointerHash JsonLocator::extend(PointerHash hash, std::string_view more) {
  for (const char c : more) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;  // the 64-bit FNV prime
  }
  return hash;
}

TextPosition JsonLocator::find(const std::string& pointer) const {
  const PointerHash hash = extend(fnv_offset_basis, pointer);
  const auto it = std::lower_bound(offsets_.begin(), offsets_.end(), hash,
                                   [](const auto& entry, PointerHash h) { return entry.first < h; });
  return position(it == offsets_.end() || it->first != hash ? 0 : it->second);
}

TextPosition JsonLocator::position(std::size_t offset) const {
  const auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const auto line = static_cast<std::size_t>(after - line_starts_.begin());  // 1-based
  return {line, offset - line_starts_[line - 1] + 1};
}

void JsonLocator::skip_blanks() {
  while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\n' || text_[at_] == '\r')) {
    ++at_;
  }
}

std::string JsonLocator::scan_string() {
  std::string value;
  ++at_;  // the opening quote
  while (at_ < text_.size() && text_[at_] != '"') {
    if (text_[at_] == '\\') ++at_;  // keys with escapes are rare; the escaped char is kept raw
    if (at_ < text_.size()) value += text_[at_++];
  }
  ++at_;  // the closing quote
  return value;
}

void JsonLocator::skip_nested_value() {
  // Deep documents are skipped by counting brackets, so the scan never recurses deeply.
  std::size_t depth = 0;
  do {
    const char c = text_[at_];
    if (c == '"') {
      scan_string();
      continue;
    }
    if (c == '{' || c == '[') ++depth;
    if (c == '}' || c == ']') --depth;
    ++at_;
  } while (at_ < text_.size() && depth > 0);
}

void JsonLocator::scan_value(PointerHash pointer, std::size_t depth) {
  offsets_.emplace_back(pointer, at_);
  if (at_ >= text_.size()) return;
  const char c = text_[at_];
  if ((c == '{' || c == '[') && depth >= max_depth) {
    skip_nested_value();
  } else if (c == '{') {
    ++at_;
    skip_blanks();
    std::vector<std::pair<std::string, std::size_t>> keys;  // this object's, with where their values start
    while (at_ < text_.size() && text_[at_] != '}') {
      std::string key = scan_string();
      skip_blanks();
      ++at_;  // ':'
      skip_blanks();
      const auto seen = std::find_if(keys.begin(), keys.end(), [&](const auto& k) { return k.first == key; });
      if (seen != keys.end()) duplicate_keys_.push_back({key, position(seen->second), position(at_)});
      const PointerHash member = extend(extend(pointer, "/"), key);
      keys.emplace_back(std::move(key), at_);
      scan_value(member, depth + 1);
      skip_blanks();
      if (at_ < text_.size() && text_[at_] == ',') ++at_;
      skip_blanks();
    }
    ++at_;
  } else if (c == '[') {
    ++at_;
    skip_blanks();
    for (std::size_t index = 0; at_ < text_.size() && text_[at_] != ']'; ++index) {
      scan_value(extend(extend(pointer, "/"), std::to_string(index)), depth + 1);
      skip_blanks();
      if (at_ < text_.size() && text_[at_] == ',') ++at_;
      skip_blanks();
    }
    ++at_;
  } else if (c == '"') {
    scan_string();
  } else {
    while (at_ < text_.size() && text_[at_] != ',' && text_[at_] != '}' && text_[at_] != ']' && text_[at_] != ' ' &&
           text_[at_] != '\n' && text_[at_] != '\r' && text_[at_] != '\t') {
      ++at_;
    }
  }
}

std::vector<Diagnostic> duplicate_key_errors(const JsonLocator& locator, const std::string& file) {
  std::vector<Diagnostic> errors;
  for (const auto& duplicate : locator.duplicate_keys()) {
    errors.push_back({file, duplicate.second.line, duplicate.second.column, Severity::error,
                      "key \"" + duplicate.key + "\" is written twice in one object (first on line " +
                          std::to_string(duplicate.first.line) + "); only one value can be kept"});
  }
  return errors;
}

}  // namespace foon
