#pragma once
/// The lab's vocabulary index files: FOON-object_index.txt, FOON-state_index.txt and
/// FOON-motion_index.txt, each line "id<TAB>label[<TAB>extra]" (extra: the WordNet sense
/// of an object, the category of a motion); lines starting with "//" are comments.

#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "foon/core/vocabulary_kind.h"
#include "foon/util/diagnostics.h"

namespace foon {

/// "FOON-object_index.txt", "FOON-state_index.txt", "FOON-motion_index.txt".
std::string vocabulary_file_name(VocabularyKind kind);

class Vocabulary {
 public:
  struct Entry {
    long id = 0;
    std::string label;
    std::string extra;
  };

  std::optional<long> id_of(VocabularyKind kind, const std::string& label) const;
  const Entry* entry_with_id(VocabularyKind kind, long id) const;
  /// The label's id; a label not yet known gets the next free id (largest + 1), so that
  /// ids already given never change.
  long assign(VocabularyKind kind, const std::string& label);
  /// Adds an entry as read. Returns false (and adds nothing) when the id or the label is
  /// already taken.
  bool add(VocabularyKind kind, Entry entry);
  /// Entries in id order.
  std::vector<Entry> entries(VocabularyKind kind) const;

  /// Reads the three files of a folder (an empty file is an empty table). A folder that
  /// is missing, not a folder, or lacks one of the three is an error, each said.
  static Vocabulary read_folder(const std::string& folder, std::vector<Diagnostic>& diagnostics);
  /// Writes the three files, replaced together (write_files_atomically). Throws WriteError.
  void write_folder(const std::string& folder) const;
  /// The three files of the folder, as (path, content), for a caller that writes them with
  /// its other outputs.
  std::vector<std::pair<std::string, std::string>> folder_files(const std::string& folder) const;
  std::string to_text(VocabularyKind kind) const;

 private:
  struct Table {
    std::map<long, Entry> by_id;
    std::unordered_map<std::string, long> by_label;
  };
  Table& table(VocabularyKind kind) { return tables_[static_cast<int>(kind)]; }
  const Table& table(VocabularyKind kind) const { return tables_[static_cast<int>(kind)]; }

  Table tables_[3];
};

}  // namespace foon
