#pragma once
/// The files an installed tool ships beside it: PREFIX/share/foon/..., found from the
/// running program's own path (PREFIX/bin/TOOL), so that an installed foon-annotate finds
/// its schema and segment maps wherever PREFIX is.

#include <optional>
#include <string>

namespace foon {

/// PREFIX/share/foon/RELATIVE when the running program is PREFIX/bin/... and that file is
/// there (a regular file); else nothing (a program run from its build folder).
std::optional<std::string> installed_file(const std::string& relative);

}  // namespace foon
