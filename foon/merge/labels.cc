#include "foon/merge/labels.h"

#include "foon/util/text_util.h"

namespace foon::merge {

void ChangeLog::record(LabelKind kind, const std::string& from, const std::string& to, const std::string& reason,
                       const std::string& file, std::size_t line) {
  ++occurrences_;
  const std::string key = vocabulary_kind_name(kind) + '\x1f' + from + '\x1f' + to + '\x1f' + reason;
  const auto [it, inserted] = index_.try_emplace(key, changes_.size());
  if (inserted) changes_.push_back({kind, from, to, reason, file, line, 0});
  ++changes_[it->second].count;
}

std::vector<Diagnostic> ChangeLog::notes() const {
  std::vector<Diagnostic> notes;
  for (const auto& change : changes_) {
    std::string message =
        vocabulary_kind_name(change.kind) + " label '" + change.from + "' " + change.reason + " to '" + change.to + "'";
    if (change.count > 1) message += " (" + std::to_string(change.count) + " times)";
    notes.push_back({change.file, change.line, 0, Severity::note, std::move(message)});
  }
  return notes;
}

}  // namespace foon::merge
