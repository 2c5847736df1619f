#pragma once
/// The skeleton of a new video's annotation (foon-annotate --new): the editor's modeline,
/// the video block and one functional unit with every key, valid as it stands, to edit.

#include <optional>
#include <string>

namespace foon::annotate {

struct NewVideo {
  std::string id;                                            ///< letters, digits, '-' and '_': it names the output file
  std::string source;                                        ///< the video's URL (or file)
  std::string title;                                         ///< may be empty
  std::string schema = "../schemas/annotation.schema.json";  ///< for the modeline, relative to the file
  /// --with-rates: the unit names its actor and success rate (which --assist weighs; left
  /// in by mistake, a made-up rate would change its trees).
  bool with_rates = false;
};

/// Why the new video cannot be written ("the id '../x' may hold only ..."), or nullopt.
std::optional<std::string> new_video_problem(const NewVideo& video);

/// The annotation's text (new_video_problem must have said nothing).
std::string skeleton_annotation(const NewVideo& video);

}  // namespace foon::annotate
