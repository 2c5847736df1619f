#pragma once
/// Which annotations are drafts (foon-annotate --list-drafts, as make asks before it
/// converts a folder): drafts are left out of a merge until a person completes them.

#include <string>
#include <vector>

#include "foon/util/diagnostics.h"

namespace foon::annotate {

/// The drafts among PATHS (files, or folders whose *.yaml are taken in name order). Only
/// files whose text holds "draft" are read whole, and only regular files are read: make
/// asks while it reads its rules, and a FIFO named *.yaml would block it (and every make
/// after) forever. One in a folder is passed over with a warning; a file that cannot be
/// read is an error. An annotation too broken to read is no draft: converting it reports
/// its errors.
std::vector<std::string> drafts_among(const std::vector<std::string>& paths, std::vector<Diagnostic>& diagnostics);

}  // namespace foon::annotate
