#include "foon/merge/id_check.h"

namespace foon::merge {

void IdChecker::check(LabelKind kind, long id, const std::string& label, const std::string& file, std::size_t line) {
  const int k = static_cast<int>(kind);
  const std::string kind_name = vocabulary_kind_name(kind);
  const std::string id_text = std::to_string(id);
  auto conflict = [&](const std::string& key, std::string message) {
    if (reported_.emplace(key, true).second) {
      conflicts_.push_back({file, line, 1, Severity::warning, std::move(message)});
    }
  };

  const auto [by_id, new_id] = label_of_id_[k].try_emplace(id, Place{label, file, line});
  if (new_id) seen_[k].emplace_back(id, label);
  if (!new_id && by_id->second.label_or_id != label) {
    const Place& first = by_id->second;
    conflict(kind_name + "#" + id_text + "#" + first.label_or_id + "#" + label,
             kind_name + " id " + id_text + " is '" + label + "' here but '" + first.label_or_id + "' at " +
                 first.file + ":" + std::to_string(first.line));
  }
  const auto [by_label, new_label] = id_of_label_[k].try_emplace(label, id, Place{id_text, file, line});
  if (!new_label && by_label->second.first != id) {
    const Place& first = by_label->second.second;
    conflict(kind_name + "@" + label + "@" + first.label_or_id + "@" + id_text,
             kind_name + " '" + label + "' has id " + id_text + " here but " + first.label_or_id + " at " + first.file +
                 ":" + std::to_string(first.line));
  }
  if (const auto* entry = index_.entry_with_id(kind, id); entry && entry->label != label) {
    conflict(kind_name + "!" + id_text + "!" + label, kind_name + " id " + id_text + " is '" + label + "' here but '" +
                                                          entry->label + "' in " + index_folder_ + "/" +
                                                          vocabulary_file_name(kind));
  } else if (const auto indexed = index_.id_of(kind, label); indexed && *indexed != id) {
    conflict(kind_name + "?" + label + "?" + id_text, kind_name + " '" + label + "' has id " + id_text + " here but " +
                                                          std::to_string(*indexed) + " in " + index_folder_ + "/" +
                                                          vocabulary_file_name(kind));
  }
}

}  // namespace foon::merge
