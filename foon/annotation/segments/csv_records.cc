// CSV records, quoted fields and all, each field with where it starts.

#include "foon/annotation/segments/csv_records.h"

namespace foon::annotate {

CsvReader::CsvReader(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {
  // A byte order mark is no part of the first column's name.
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") at_ = line_start_ = 3;
}

bool CsvReader::fail(std::size_t line, std::size_t column, std::string message) {
  problem_ = Diagnostic{file_, line, column, Severity::error, std::move(message)};
  at_ = text_.size();
  return false;
}

std::optional<CsvRecord> CsvReader::next() {
  // Blank lines between records are no records.
  while (at_ < text_.size() && (text_[at_] == '\n' || text_[at_] == '\r')) {
    if (text_[at_] == '\n') {
      ++line_;
      line_start_ = at_ + 1;
    }
    ++at_;
  }
  if (at_ >= text_.size() || problem_) return std::nullopt;
  CsvRecord record;
  while (true) {
    CsvField field;
    field.line = line_;
    field.column = at_ - line_start_ + 1;
    if (at_ < text_.size() && text_[at_] == '"') {
      ++at_;
      while (true) {
        const std::size_t quote = text_.find('"', at_);
        if (quote == std::string_view::npos) {
          fail(field.line, field.column, "a quoted field that never ends: its closing '\"' is missing");
          return std::nullopt;
        }
        for (std::size_t i = at_; i < quote; ++i) {
          if (text_[i] == '\n') {
            ++line_;
            line_start_ = i + 1;
          }
        }
        field.text.append(text_.substr(at_, quote - at_));
        at_ = quote + 1;
        if (field.text.size() > most_field_bytes) {
          fail(field.line, field.column,
               "a field of more than " + std::to_string(most_field_bytes) + " bytes, which no segment holds");
          return std::nullopt;
        }
        if (at_ < text_.size() && text_[at_] == '"') {  // "" is one quote
          field.text.push_back('"');
          ++at_;
          continue;
        }
        break;
      }
      if (at_ < text_.size() && text_[at_] != ',' && text_[at_] != '\n' && text_[at_] != '\r') {
        fail(line_, at_ - line_start_ + 1, "text after a quoted field's closing '\"' (a quote inside a field is \"\")");
        return std::nullopt;
      }
    } else {
      const std::size_t stop = text_.find_first_of(",\n\r\"", at_);
      const std::size_t end = stop == std::string_view::npos ? text_.size() : stop;
      if (end - at_ > most_field_bytes) {
        fail(field.line, field.column,
             "a field of more than " + std::to_string(most_field_bytes) + " bytes, which no segment holds");
        return std::nullopt;
      }
      if (end < text_.size() && text_[end] == '"') {
        fail(line_, end - line_start_ + 1, "a '\"' inside a field that is not quoted (quote the field, and double it)");
        return std::nullopt;
      }
      field.text.assign(text_.substr(at_, end - at_));
      at_ = end;
    }
    record.push_back(std::move(field));
    if (at_ >= text_.size()) break;
    if (text_[at_] == ',') {
      ++at_;
      continue;
    }
    // The end of the record: "\n" or "\r\n" (a lone "\r" too).
    if (text_[at_] == '\r') ++at_;
    if (at_ < text_.size() && text_[at_] == '\n') ++at_;
    ++line_;
    line_start_ = at_;
    break;
  }
  return record;
}

}  // namespace foon::annotate
