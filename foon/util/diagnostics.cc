#include "foon/util/diagnostics.h"

#include <algorithm>

namespace foon {

const char* severity_name(Severity severity) {
  switch (severity) {
    case Severity::note:
      return "note";
    case Severity::warning:
      return "warning";
    case Severity::error:
      return "error";
  }
  return "error";
}

std::string located_message(const Diagnostic& d) {
  std::string text;
  if (!d.file.empty()) {
    text += d.file;
    if (d.line > 0) {
      text += ':' + std::to_string(d.line);
      if (d.column > 0) text += ':' + std::to_string(d.column);
    }
    text += ": ";
  }
  return text + d.message;
}

std::string format_diagnostic(const std::string& tool, const Diagnostic& d) {
  return tool + ": " + severity_name(d.severity) + ": " + located_message(d);
}

std::size_t count_errors(const std::vector<Diagnostic>& diagnostics) {
  return std::count_if(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::error; });
}

std::size_t count_warnings(const std::vector<Diagnostic>& diagnostics) {
  return std::count_if(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::warning; });
}

}  // namespace foon
