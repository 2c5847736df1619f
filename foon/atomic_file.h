#pragma once
/// Writing outputs so that a failure never leaves a half-written or damaged file.

#include <string>

namespace foon {

/// Writes content to a temporary file beside path, flushes it to disk, then renames it
/// over path. On any failure the temporary file is removed, path is untouched, and
/// WriteError is thrown. A path of "-" writes to standard output.
void write_file_atomically(const std::string& path, const std::string& content);

/// Makes a folder and its parents; throws WriteError when it cannot.
void make_folders(const std::string& folder);

}  // namespace foon
