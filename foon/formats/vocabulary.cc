#include "foon/formats/vocabulary.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "foon/formats/label_rule.h"
#include "foon/util/atomic_file.h"
#include "foon/util/file_bytes.h"
#include "foon/util/text_util.h"

namespace foon {

namespace {
constexpr VocabularyKind all_kinds[] = {VocabularyKind::object, VocabularyKind::state, VocabularyKind::motion};
}

std::string vocabulary_file_name(VocabularyKind kind) {
  return "FOON-" + vocabulary_kind_name(kind) + "_index.txt";
}

std::optional<long> Vocabulary::id_of(VocabularyKind kind, const std::string& label) const {
  const auto& by_label = table(kind).by_label;
  const auto it = by_label.find(label);
  if (it == by_label.end()) return std::nullopt;
  return it->second;
}

const Vocabulary::Entry* Vocabulary::entry_with_id(VocabularyKind kind, long id) const {
  const auto& by_id = table(kind).by_id;
  const auto it = by_id.find(id);
  return it == by_id.end() ? nullptr : &it->second;
}

long Vocabulary::assign(VocabularyKind kind, const std::string& label) {
  if (auto id = id_of(kind, label)) return *id;
  Table& t = table(kind);
  const long id = t.by_id.empty() ? 0 : t.by_id.rbegin()->first + 1;
  t.by_id.emplace(id, Entry{id, label, ""});
  t.by_label.emplace(label, id);
  return id;
}

bool Vocabulary::add(VocabularyKind kind, Entry entry) {
  Table& t = table(kind);
  if (t.by_id.count(entry.id) || t.by_label.count(entry.label)) return false;
  t.by_label.emplace(entry.label, entry.id);
  t.by_id.emplace(entry.id, std::move(entry));
  return true;
}

std::vector<Vocabulary::Entry> Vocabulary::entries(VocabularyKind kind) const {
  std::vector<Entry> list;
  for (const auto& [id, entry] : table(kind).by_id) list.push_back(entry);
  return list;
}

namespace {

/// Why a folder given as an index is none: it is missing, not a folder, or lacks one of the
/// three files (each said); an index that checks nothing would let every id pass unseen.
bool index_folder_holds_all(const std::string& folder, std::vector<Diagnostic>& diagnostics) {
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0) {
    diagnostics.push_back(
        {folder, 0, 0, Severity::error, std::string("cannot open the index folder: ") + std::strerror(errno)});
    return false;
  }
  if (!S_ISDIR(info.st_mode)) {
    diagnostics.push_back({folder, 0, 0, Severity::error,
                           "is a file, not an index folder (the folder of " + vocabulary_file_name(all_kinds[0]) +
                               ", " + vocabulary_file_name(all_kinds[1]) + " and " +
                               vocabulary_file_name(all_kinds[2]) + ")"});
    return false;
  }
  bool all = true;
  for (const auto kind : all_kinds) {
    const std::string path = folder + "/" + vocabulary_file_name(kind);
    if (::access(path.c_str(), F_OK) == 0) continue;
    diagnostics.push_back({path, 0, 0, Severity::error,
                           "missing: an index folder holds all three index files (an empty one for an empty table)"});
    all = false;
  }
  return all;
}

}  // namespace

Vocabulary Vocabulary::read_folder(const std::string& folder, std::vector<Diagnostic>& diagnostics) {
  Vocabulary vocabulary;
  if (!index_folder_holds_all(folder, diagnostics)) return vocabulary;
  for (const auto kind : all_kinds) {
    const std::string path = folder + "/" + vocabulary_file_name(kind);
    std::string error;
    const auto bytes = FileBytes::open(path, error, FileBytes::most_small);
    if (!bytes) {
      diagnostics.push_back({path, 0, 0, Severity::error, error});
      continue;
    }
    std::string_view rest = bytes->view();
    std::size_t number = 0;
    while (!rest.empty()) {
      const std::size_t end = std::min(rest.find('\n'), rest.size());
      std::string line(rest.substr(0, end));
      rest.remove_prefix(std::min(end + 1, rest.size()));
      ++number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (trim(line).empty() || line.rfind("//", 0) == 0) continue;
      if (auto fault = text_line_error(path, number, line)) {
        diagnostics.push_back(std::move(*fault));
        continue;
      }
      const auto fields = split(line, '\t');
      const bool numeric =
          !fields[0].empty() && fields[0].size() < 12 && fields[0].find_first_not_of("0123456789") == std::string::npos;
      if (!numeric || fields.size() < 2) {
        diagnostics.push_back(
            {path, number, 1, Severity::error, "expected 'id<TAB>label', with a whole number as the id"});
        continue;
      }
      Entry entry{std::stol(fields[0]), fields[1],
                  fields.size() > 2 ? join({fields.begin() + 2, fields.end()}, "\t") : ""};
      if (const Entry* other = vocabulary.entry_with_id(kind, entry.id)) {
        diagnostics.push_back(
            {path, number, 1, Severity::warning,
             "id " + fields[0] + " is given to '" + other->label + "' already; '" + entry.label + "' is ignored"});
      } else if (vocabulary.id_of(kind, entry.label)) {
        diagnostics.push_back({path, number, fields[0].size() + 2, Severity::warning,
                               "'" + entry.label + "' has id " + std::to_string(*vocabulary.id_of(kind, entry.label)) +
                                   " already; id " + fields[0] + " is ignored"});
      } else {
        vocabulary.add(kind, std::move(entry));
      }
    }
  }
  return vocabulary;
}

std::string Vocabulary::to_text(VocabularyKind kind) const {
  std::ostringstream out;
  for (const auto& [id, entry] : table(kind).by_id) {
    out << id << '\t' << entry.label;
    if (!entry.extra.empty()) out << '\t' << entry.extra;
    out << '\n';
  }
  return out.str();
}

std::vector<std::pair<std::string, std::string>> Vocabulary::folder_files(const std::string& folder) const {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto kind : all_kinds) files.emplace_back(folder + "/" + vocabulary_file_name(kind), to_text(kind));
  return files;
}

void Vocabulary::write_folder(const std::string& folder) const {
  make_folders(folder);
  write_files_atomically(folder_files(folder));
}

}  // namespace foon
