#include "foon/annotation/known_labels.h"

#include <algorithm>
#include <filesystem>
#include <tuple>

#include "foon/annotation/annotation.h"
#include "foon/formats/formats.h"
#include "foon/formats/label_rules.h"
#include "foon/util/file_bytes.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

constexpr VocabularyKind all_kinds[] = {VocabularyKind::object, VocabularyKind::state, VocabularyKind::motion};

void add_object(KnownLabels& known, const ObjectNode& object, const std::string& file) {
  known.add(VocabularyKind::object, object.label, file);
  for (const auto& state : object.states) {
    known.add(VocabularyKind::state, state.label, file);
    if (state.related_object) known.add(VocabularyKind::object, *state.related_object, file);
    if (state.ingredients) {
      for (const auto& ingredient : *state.ingredients) {
        if (!trim(ingredient).empty()) known.add(VocabularyKind::object, std::string(trim(ingredient)), file);
      }
    }
  }
}

/// Edits from a to b, a swap of two neighbours counting as one ("contians"), or limit + 1
/// once more than limit.
/// Only the cells within limit of the diagonal are worked out (the others are more than
/// limit edits away), so that a long label costs its length times the limit, not squared.
std::size_t typing_distance(std::string_view a, std::string_view b, std::size_t limit) {
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > limit) return limit + 1;
  const std::size_t too_far = limit + 1;
  std::vector<std::size_t> before(b.size() + 1, too_far), previous(b.size() + 1, too_far), row(b.size() + 1, too_far);
  for (std::size_t j = 0; j <= b.size() && j <= limit; ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    const std::size_t first = i > limit ? i - limit : 1;
    const std::size_t last = std::min(b.size(), i + limit);
    // The row's buffer held an earlier row, whose band lay further left: the two cells
    // left of this band, which the recurrence reads, are cleared (those right of it were
    // never written).
    for (std::size_t j = first >= 2 ? first - 2 : 0; j < first; ++j) row[j] = too_far;
    row[0] = i <= limit ? i : too_far;
    std::size_t smallest = row[0];
    for (std::size_t j = first; j <= last; ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({previous[j] + 1, row[j - 1] + 1, substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) row[j] = std::min(row[j], before[j - 2] + 1);
      smallest = std::min(smallest, row[j]);
    }
    if (smallest > limit) return limit + 1;
    before.swap(previous);
    previous.swap(row);
  }
  return std::min(previous[b.size()], limit + 1);
}

bool is_annotation_file(const std::filesystem::path& path) {
  return path.extension() == ".yaml" && path.filename() != "labels.yaml";
}

/// The annotations of a folder, in name order (so that the first spelling kept is the same
/// on every machine), and its labels file.
void add_folder(KnownLabels& known, const std::string& folder, std::vector<Diagnostic>& diagnostics) {
  std::error_code error;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    std::error_code type_error;
    if (entry.is_regular_file(type_error) && is_annotation_file(entry.path())) files.push_back(entry.path());
  }
  if (error) {
    diagnostics.push_back({folder, 0, 0, Severity::error, "cannot list the folder: " + error.message()});
    return;
  }
  std::sort(files.begin(), files.end());
  for (const auto& path : files) {
    std::string open_error;
    // (Regular files only, as listed: a FIFO put in one's place since would block.)
    const auto bytes = FileBytes::open_regular(path.string(), open_error, FileBytes::most_small);
    if (!bytes) {
      diagnostics.push_back({path.string(), 0, 0, Severity::warning,
                             "cannot be read (" + open_error + "): its labels are not counted in the corpus"});
      continue;
    }
    const auto result = read_annotation(bytes->view(), path.string());
    // One with errors is left out: checked itself, it says them. So is a draft: its labels
    // are what the segments maps made of a narration, not yet an annotator's.
    if (!result.annotation || result.annotation->draft) continue;
    known.add_annotation(*result.annotation, path.string());
  }
  const std::filesystem::path labels_file = std::filesystem::path(folder) / "labels.yaml";
  if (std::filesystem::is_regular_file(labels_file, error)) {
    const LabelRules rules = read_label_rules(labels_file.string(), diagnostics);
    for (const auto kind : all_kinds) {
      for (const auto& [from, to] : rules.map(kind)) {
        known.add(kind, from, labels_file.string());
        known.add(kind, to, labels_file.string());
      }
    }
  }
}

bool holds_index_files(const std::string& folder) {
  std::error_code error;
  return std::any_of(std::begin(all_kinds), std::end(all_kinds), [&](VocabularyKind kind) {
    return std::filesystem::exists(std::filesystem::path(folder) / vocabulary_file_name(kind), error);
  });
}

}  // namespace

std::string KnownLabels::file_key(const std::string& file) {
  std::error_code error;
  const auto canonical = std::filesystem::weakly_canonical(file, error);
  return error ? file : canonical.string();
}

void KnownLabels::add(VocabularyKind kind, const std::string& label, const std::string& file, std::size_t uses) {
  const std::string key = normalised_label(label);
  if (key.empty()) return;
  Uses& entry = labels_[static_cast<int>(kind)][key];
  if (entry.label.empty()) entry.label = label;
  auto [known_key, added] = file_keys_.try_emplace(file);  // a path resolved once, not at each use
  if (added) known_key->second = file_key(file);
  const std::string& key_of_file = known_key->second;
  entry.total += uses;
  entry.by_file[key_of_file] += uses;
  uses_by_file_[key_of_file] += uses;
}

void KnownLabels::add_unit(const std::vector<ObjectNode>& inputs, const std::string& motion,
                           const std::vector<ObjectNode>& outputs, const std::string& file) {
  for (const auto& object : inputs) add_object(*this, object, file);
  add(VocabularyKind::motion, motion, file);
  for (const auto& object : outputs) add_object(*this, object, file);
}

void KnownLabels::add_annotation(const Annotation& annotation, const std::string& file) {
  const auto nodes = [](const std::vector<AnnotatedObject>& objects) {
    std::vector<ObjectNode> result;
    result.reserve(objects.size());
    for (const auto& object : objects) result.push_back(object.node);
    return result;
  };
  for (const auto& unit : annotation.units) add_unit(nodes(unit.inputs), unit.motion, nodes(unit.outputs), file);
  const std::string key = file_key(file);
  if (!annotation.video_id.empty() && video_of_file_.emplace(key, annotation.video_id).second) {
    files_of_video_[annotation.video_id].push_back(key);
  }
}

std::vector<std::string> KnownLabels::same_video(const std::string& file_key) const {
  const auto video = video_of_file_.find(file_key);
  if (video == video_of_file_.end()) return {file_key};
  return files_of_video_.at(video->second);
}

std::size_t KnownLabels::uses_besides(VocabularyKind kind, const std::string& label,
                                      const std::string& file_key) const {
  return uses_besides(kind, label, same_video(file_key));
}

std::size_t KnownLabels::uses_besides(VocabularyKind kind, const std::string& label,
                                      const std::vector<std::string>& files) const {
  const auto& table = labels_[static_cast<int>(kind)];
  const auto found = table.find(normalised_label(label));
  if (found == table.end()) return 0;
  std::size_t uses = found->second.total;
  for (const auto& file : files) {
    const auto own = found->second.by_file.find(file);
    if (own != found->second.by_file.end()) uses -= own->second;
  }
  return uses;
}

std::vector<std::pair<std::string, std::size_t>> KnownLabels::nearest(VocabularyKind kind, const std::string& label,
                                                                      const std::string& file_key,
                                                                      std::size_t limit) const {
  const std::string key = normalised_label(label);
  // A slip of the keys, not another word: one edit (a swap of two letters is one), two in
  // a label of a dozen letters or more ('flipped' is not 'whipped').
  const std::size_t most_edits = key.size() >= 12 ? 2 : 1;
  const std::vector<std::string> not_counted = same_video(file_key);
  std::vector<std::tuple<std::size_t, std::size_t, std::string>> found;  // edits, uses, label
  for (const auto& [other, uses] : labels_[static_cast<int>(kind)]) {
    if (other == key) continue;
    const std::size_t edits = typing_distance(key, other, most_edits);
    if (edits > most_edits) continue;
    const std::size_t elsewhere = uses_besides(kind, other, not_counted);
    if (elsewhere > 0) found.emplace_back(edits, elsewhere, uses.label);
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return std::tie(std::get<0>(a), std::get<1>(b), std::get<2>(a)) <
           std::tie(std::get<0>(b), std::get<1>(a), std::get<2>(b));
  });
  std::vector<std::pair<std::string, std::size_t>> result;
  for (std::size_t i = 0; i < found.size() && i < limit; ++i)
    result.emplace_back(std::get<2>(found[i]), std::get<1>(found[i]));
  return result;
}

bool KnownLabels::used_besides(const std::string& file_key) const {
  const std::vector<std::string> not_counted = same_video(file_key);
  return std::any_of(uses_by_file_.begin(), uses_by_file_.end(), [&](const auto& file_uses) {
    return std::find(not_counted.begin(), not_counted.end(), file_uses.first) == not_counted.end();
  });
}

bool KnownLabels::empty() const {
  return std::all_of(std::begin(labels_), std::end(labels_), [](const auto& table) { return table.empty(); });
}

KnownLabels corpus_labels(const std::string& folder, std::vector<Diagnostic>& diagnostics) {
  KnownLabels known("elsewhere in the corpus");
  add_folder(known, folder, diagnostics);
  return known;
}

std::string corpus_folder_of(const std::string& file) {
  if (file == "-") return "";
  const std::string folder = std::filesystem::path(file).parent_path().string();
  return folder.empty() ? "." : folder;
}

KnownLabels labels_to_check(const std::string& file, const std::string& vocabulary,
                            std::vector<Diagnostic>& diagnostics) {
  LabelSources sources(vocabulary, nullptr, diagnostics);  // the tool's choice, for one file
  return sources.of(file, diagnostics);
}

KnownLabels index_labels(const Vocabulary& vocabulary) {
  KnownLabels known("in the vocabulary index", false);
  for (const auto kind : all_kinds) {
    for (const auto& entry : vocabulary.entries(kind)) known.add(kind, entry.label, "");
  }
  return known;
}

LabelSources::LabelSources(const std::string& vocabulary, const Vocabulary* index,
                           std::vector<Diagnostic>& diagnostics) {
  if (!vocabulary.empty()) {
    const std::size_t errors_before = count_errors(diagnostics);
    given_ = vocabulary_labels(vocabulary, diagnostics);
    failed_ = count_errors(diagnostics) > errors_before;
  } else if (index != nullptr) {
    given_ = index_labels(*index);
  }
}

const KnownLabels& LabelSources::of(const std::string& file, std::vector<Diagnostic>& diagnostics) {
  if (given_) return *given_;
  const std::string folder = corpus_folder_of(file);
  if (folder.empty()) return none_;
  auto [corpus, added] = by_folder_.try_emplace(folder);
  if (added) {
    // The folder is what the file is checked against, not the input: what is wrong with it
    // (a labels file that does not read, a folder that cannot be listed) is a warning, and
    // the file is checked against what could be read.
    std::vector<Diagnostic> problems;
    corpus->second = corpus_labels(folder, problems);
    for (auto& problem : problems) {
      if (problem.severity == Severity::error) {
        problem.severity = Severity::warning;
        problem.message += " (the corpus's labels are read without it)";
      }
      diagnostics.push_back(std::move(problem));
    }
  }
  return corpus->second;
}

KnownLabels vocabulary_labels(const std::string& path, std::vector<Diagnostic>& diagnostics) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    diagnostics.push_back({path, 0, 0, Severity::error, "no such file or folder (--vocabulary)"});
    return {};
  }
  KnownLabels known;
  if (std::filesystem::is_directory(status)) {
    if (holds_index_files(path)) {
      known = index_labels(Vocabulary::read_folder(path, diagnostics));
    } else {
      known = KnownLabels("elsewhere in the corpus");
      add_folder(known, path, diagnostics);
    }
  } else if (std::filesystem::path(path).extension() == ".yaml") {
    std::string open_error;
    const auto bytes = FileBytes::open(path, open_error, FileBytes::most_small);
    if (!bytes) {
      diagnostics.push_back({path, 0, 0, Severity::error, open_error});
      return {};
    }
    AnnotationResult result = read_annotation(bytes->view(), path);
    for (auto& d : result.diagnostics) {
      if (d.severity == Severity::error) diagnostics.push_back(std::move(d));
    }
    if (!result.annotation) return {};
    known = KnownLabels("in " + path);
    known.add_annotation(*result.annotation, path);
  } else {
    ReadResult read = read_file(path);
    // Its warnings are the vocabulary's business, not the annotation's: only errors stop it.
    for (auto& d : read.diagnostics) {
      if (d.severity == Severity::error) diagnostics.push_back(std::move(d));
    }
    if (count_errors(diagnostics) > 0) return {};
    known = KnownLabels("in " + path);
    for (std::size_t u = 0; u < read.foon.unit_count(); ++u) {
      const FunctionalUnit unit = read.foon.unit(u);
      known.add_unit(unit.inputs, unit.motion.label, unit.outputs, path);
    }
  }
  if (known.empty() && count_errors(diagnostics) == 0) {
    diagnostics.push_back({path, 0, 0, Severity::error,
                           "holds no label to check annotations against (--vocabulary takes a folder of "
                           "annotations or of the lab's index files, a FOON or a pack)"});
  }
  return known;
}

}  // namespace foon::annotate
