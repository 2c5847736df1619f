#pragma once
/// Existing FOON subgraphs (any dialect the library reads) as annotation YAML, so that the
/// lab's annotations can move to the new format.

#include <string>
#include <vector>

#include "foon/core/foon.h"
#include "foon/util/diagnostics.h"

namespace foon::annotate {

/// The annotation YAML of a subgraph. Times that are not valid annotation times (the lab's
/// files hold a few, such as "1:116", "<1:54-1:57,1:58-2:01>", or "4:21:50" meaning
/// minutes, seconds and hundredths) are kept in a comment beside the unit and left out
/// (assumed), each reported as a warning.
std::string to_annotation_yaml(const Foon& subgraph, const std::string& video_id, const std::string& file,
                               std::vector<Diagnostic>& diagnostics);

}  // namespace foon::annotate
