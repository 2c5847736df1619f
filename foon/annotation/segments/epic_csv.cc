// EPIC-KITCHENS' segment CSVs, of either release, read by their columns' names.

#include <charconv>
#include <map>

#include "foon/annotation/segments/csv_records.h"
#include "foon/annotation/segments/segment_readers.h"
#include "foon/core/times.h"
#include "foon/formats/label_rule.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

/// The columns a segment needs, and those it may use.
const std::vector<std::string> needed_columns = {"video_id", "start_timestamp", "stop_timestamp"};

/// EPIC-KITCHENS' lists: "['plate', 'board:cutting']", "[2, 18]", written by Python.
std::optional<std::vector<std::string>> python_list(std::string_view text) {
  text = trim(text);
  if (text.size() < 2 || text.front() != '[' || text.back() != ']') return std::nullopt;
  std::vector<std::string> items;
  std::size_t at = 1;
  const std::size_t end = text.size() - 1;
  while (true) {
    while (at < end && text[at] == ' ') ++at;
    if (at >= end) break;
    std::string item;
    if (text[at] == '\'' || text[at] == '"') {
      const char quote = text[at++];
      while (at < end && text[at] != quote) {
        if (text[at] == '\\' && at + 1 < end) ++at;
        item.push_back(text[at++]);
      }
      if (at >= end) return std::nullopt;
      ++at;
    } else {
      // An unquoted item is a number ([2, 18]): a bracket or a quote in it is a list
      // written wrong ("[['plate']"), not a noun.
      while (at < end && text[at] != ',') item.push_back(text[at++]);
      item = std::string(trim(item));
      if (item.find_first_of("[]'\"") != std::string::npos) return std::nullopt;
    }
    items.push_back(std::move(item));
    while (at < end && text[at] == ' ') ++at;
    if (at >= end) break;
    if (text[at] != ',') return std::nullopt;
    ++at;
  }
  return items;
}

std::optional<long> class_number(std::string_view text) {
  long value = 0;
  text = trim(text);
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < 0) return std::nullopt;
  return value;
}

class EpicReader {
 public:
  EpicReader(std::string_view text, const std::string& file) : csv_(text, file), file_(file) {}

  SegmentsRead read() {
    SegmentsRead result;
    result.format = "EPIC-KITCHENS CSV";
    const auto header = csv_.next();
    if (!header) return finish(result);
    for (std::size_t i = 0; i < header->size(); ++i) column_[std::string(trim((*header)[i].text))] = i;
    // The releases name their rows differently: narration_id (EPIC-KITCHENS-100), uid (55).
    if (column_.count("narration_id"))
      result.release = "EPIC-KITCHENS-100";
    else if (column_.count("uid"))
      result.release = "EPIC-KITCHENS-55";
    for (const auto& name : needed_columns) {
      if (!column_.count(name)) error(1, 1, "the EPIC-KITCHENS CSV has no column '" + name + "'");
    }
    if (!column_.count("narration") && !column_.count("verb")) {
      error(1, 1, "the EPIC-KITCHENS CSV has neither a 'narration' nor a 'verb' column: no segment says what it is");
    }
    if (!diagnostics_.empty()) return finish(result);
    while (auto record = csv_.next()) {
      if (record->size() != header->size()) {
        error(record->front().line, 1,
              "this row has " + std::to_string(record->size()) + " fields; the header names " +
                  std::to_string(header->size()) + " columns");
        continue;
      }
      if (auto segment = read_row(*record)) {
        segment->order = result.segments.size();
        result.segments.push_back(std::move(*segment));
      }
    }
    if (result.segments.empty() && diagnostics_.empty() && !csv_.problem()) {
      error(1, 1, "the EPIC-KITCHENS CSV holds no segment");
    }
    return finish(result);
  }

 private:
  SegmentsRead& finish(SegmentsRead& result) {
    if (csv_.problem()) diagnostics_.push_back(*csv_.problem());
    if (uneven_.count > 0) {
      diagnostics_.push_back({file_, uneven_.first_line, 0, Severity::note,
                              std::to_string(uneven_.count) +
                                  " rows (the first here) list another number of noun classes than nouns: each noun "
                                  "takes the class at its place"});
    }
    result.diagnostics = std::move(diagnostics_);
    return result;
  }

  void error(std::size_t line, std::size_t column, std::string message) {
    diagnostics_.push_back({file_, line, column, Severity::error, std::move(message)});
  }

  const CsvField* field(const CsvRecord& record, const std::string& name) const {
    const auto found = column_.find(name);
    return found == column_.end() ? nullptr : &record[found->second];
  }

  /// A text field that becomes part of a draft: it must be a FOON field.
  bool fits(const CsvField& field, const std::string& what) {
    if (const auto fault = field_fault(field.text)) {
      error(field.line, field.column, what + " '" + excerpt(field.text) + "' " + *fault);
      return false;
    }
    return true;
  }

  std::optional<Segment> read_row(const CsvRecord& record) {
    const std::size_t errors_before = diagnostics_.size();
    Segment segment;
    segment.line = record.front().line;
    const CsvField& video = *field(record, "video_id");
    segment.video = std::string(trim(video.text));
    if (!is_plain_video_id(segment.video)) {
      error(video.line, video.column,
            "the video id '" + excerpt(segment.video) +
                "' may hold only letters, digits, '-' and '_' (it names the draft's file)");
    }
    read_time(*field(record, "start_timestamp"), segment.start, segment.start_s);
    read_time(*field(record, "stop_timestamp"), segment.end, segment.end_s);
    if (diagnostics_.size() == errors_before && segment.end_s < segment.start_s) {
      const CsvField& stop = *field(record, "stop_timestamp");
      error(stop.line, stop.column, "this segment ends (" + segment.end + ") before it starts (" + segment.start + ")");
    }
    if (const CsvField* narration = field(record, "narration"); narration && fits(*narration, "the narration")) {
      segment.narration = std::string(trim(narration->text));
    }
    if (const CsvField* verb = field(record, "verb"); verb && fits(*verb, "the verb")) {
      segment.verb = to_lower(trim(verb->text));
    }
    if (const CsvField* verb_class = field(record, "verb_class"); verb_class && !trim(verb_class->text).empty()) {
      segment.verb_class = class_number(verb_class->text);
      if (!segment.verb_class)
        error(verb_class->line, verb_class->column,
              "the verb class '" + excerpt(verb_class->text) + "' is no class number");
    }
    read_nouns(record, segment);
    if (diagnostics_.size() == errors_before && segment.narration.empty() && segment.verb.empty()) {
      error(segment.line, 1, "this row says no action: its narration and its verb are empty");
    }
    if (diagnostics_.size() > errors_before) return std::nullopt;
    return segment;
  }

  void read_time(const CsvField& field, std::string& text, double& seconds) {
    text = std::string(trim(field.text));
    const auto parsed = parse_time(text);
    if (!parsed) {
      error(field.line, field.column,
            "malformed time '" + excerpt(text) + "'; EPIC-KITCHENS writes hh:mm:ss.ss (00:01:02.37)");
      return;
    }
    seconds = *parsed;
  }

  void read_nouns(const CsvRecord& record, Segment& segment) {
    std::vector<std::string> words;
    const CsvField* all = field(record, "all_nouns");
    if (all && !trim(all->text).empty()) {
      const auto list = python_list(all->text);
      if (!list) {
        error(all->line, all->column, "all_nouns '" + excerpt(all->text) + "' is no list ['plate', 'knife']");
        return;
      }
      words = *list;
    } else if (const CsvField* noun = field(record, "noun"); noun && !trim(noun->text).empty()) {
      words.emplace_back(trim(noun->text));
    }
    std::vector<std::optional<long>> classes(words.size());
    if (const CsvField* all_classes = field(record, "all_noun_classes");
        all && all_classes && !trim(all_classes->text).empty()) {
      const auto list = python_list(all_classes->text);
      if (!list) {
        error(all_classes->line, all_classes->column,
              "all_noun_classes '" + excerpt(all_classes->text) + "' is no list [2, 18]");
        return;
      }
      // EPIC-KITCHENS-55 has rows with more classes than nouns ("throw things into garbage
      // bin": ['celery'], [185, 25]): the nouns take the classes in order, and a note says so.
      if (list->size() != words.size()) {
        if (uneven_.count == 0) uneven_.first_line = all_classes->line;
        ++uneven_.count;
      }
      for (std::size_t i = 0; i < list->size() && i < words.size(); ++i) classes[i] = class_number((*list)[i]);
    } else if (const CsvField* noun_class = field(record, "noun_class"); noun_class && words.size() == 1) {
      classes[0] = class_number(noun_class->text);
    }
    for (std::size_t i = 0; i < words.size(); ++i) {
      CsvField as_field{words[i], all ? all->line : segment.line, all ? all->column : 1};
      if (trim(words[i]).empty() || !fits(as_field, "the noun")) continue;
      segment.nouns.push_back({to_lower(trim(words[i])), classes[i], ""});
    }
  }

  CsvReader csv_;
  std::string file_;
  std::map<std::string, std::size_t> column_;
  std::vector<Diagnostic> diagnostics_;
  struct {
    std::size_t count = 0, first_line = 0;
  } uneven_;
};

}  // namespace

SegmentsRead read_epic_csv(std::string_view text, const std::string& file) {
  return EpicReader(text, file).read();
}

}  // namespace foon::annotate
