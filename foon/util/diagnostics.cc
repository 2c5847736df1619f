#include "foon/util/diagnostics.h"

#include <algorithm>

#include "foon/util/enum_names.h"

namespace foon {

namespace {
constexpr EnumNames<Severity, 3> severities{
    {{{Severity::note, "note"}, {Severity::warning, "warning"}, {Severity::error, "error"}}}, "error"};
}  // namespace

const char* severity_name(Severity severity) {
  return severities.name(severity);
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
