#pragma once
/// The names of a retrieval's output files, as foon-retrieve writes them in -o DIR:
/// DIR/output_<METHOD>_<goal>.<ext>, every goal asked for with a file of its own.

#include <string>
#include <utility>
#include <vector>

#include "foon/search/search.h"

namespace foon::retrieve {

/// A label as part of a file name: '/' (and '%', which escapes it) percent-encoded, so that
/// a goal's label ("salt/pepper", or "../../x" from a hostile goals file) never names a
/// folder and every output stays in the one asked for.
std::string file_name_part(const std::string& label);

/// "DIR/output_OPTIMAL_ice": the name of a goal's outputs by a method, before the extension.
std::string output_stem(const std::string& folder, search::Method method, const std::string& goal_name);

/// What an output holds, as a clash of two names says it: "'ice' by bfs".
std::string held_by(const std::string& goal_name, search::Method method);

/// Outputs to write, each with what it holds (said when two would have one name).
struct NamedOutputs {
  std::vector<std::pair<std::string, std::string>> files;  ///< (path, text)
  std::vector<std::string> holds;                          ///< one a file

  void add(std::string path, std::string text, std::string held);
  /// Writes every file, all replaced together (write_files_atomically). Goals are named
  /// apart (resolve_goals), but a label may still spell another goal's file: a goal
  /// 'x_assist1' beside --assist on 'x'. Such a run throws WriteError and writes nothing,
  /// rather than one tree over another.
  void write() const;
};

}  // namespace foon::retrieve
