#pragma once
/// Writing a Foon in each format of formats.h.

#include <string>

#include "foon/formats.h"
#include "foon/vocabulary.h"

namespace foon {

struct WriteOptions {
  bool crlf = false;  ///< text formats: end lines with CR LF, as the lab's FOON-111 files do
  /// lab format: where nodes without an id get theirs (labels not in it are added with new
  /// ids). Nodes that have an id keep it. When null, a fresh vocabulary is used.
  Vocabulary* vocabulary = nullptr;
};

/// The whole file in the given format.
std::string write_foon(const Foon& foon, Format format, const WriteOptions& options = {});

std::string write_text(const Foon& foon, Format format, const WriteOptions& options);
std::string write_json(const Foon& foon);
std::string write_json_lab(const Foon& foon);
/// Object nodes as green circles (label and states), motion nodes as red boxes (motion and
/// time), left to right, as in Fig. 2 of the FOON papers.
std::string write_dot(const Foon& foon);

/// A motion's time for people: "0:12–0:41", or "" when assumed.
std::string time_range_text(const MotionNode& motion);

}  // namespace foon
