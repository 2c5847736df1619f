// A folder of review pages: its index page, and the way from a page's folder to an
// annotation's (review_page.h declares both).

#include <filesystem>
#include <sstream>

#include "foon/present/html.h"
#include "foon/present/review_page.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

std::string review_index(const std::vector<ReviewEntry>& entries) {
  std::ostringstream out;
  std::size_t units = 0, warnings = 0, errors = 0;
  for (const auto& entry : entries) {
    units += entry.units;
    warnings += entry.warnings;
    errors += entry.errors;
  }
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>FOON review</title>\n"
      << "<style>body{font:15px/1.45 system-ui,sans-serif;margin:1rem 1.5rem}table{border-collapse:collapse}"
      << "td,th{padding:.2rem .8rem;border-bottom:1px solid #ddd;text-align:left}td.n{text-align:right}</style>\n"
      << "</head>\n<body>\n<h1>FOON review</h1>\n<p>" << counted(entries.size(), "video") << ", "
      << counted(units, "unit") << ", " << counted(warnings, "warning") << ", " << counted(errors, "error")
      << ".</p>\n<table>\n"
      << "<tr><th>video</th><th>units</th><th>warnings</th><th>errors</th></tr>\n";
  for (const auto& entry : entries) {
    out << "<tr><td><a href=\"" << html_escape(entry.page) << "\">" << html_escape(entry.title)
        << "</a></td><td class=\"n\">" << entry.units << "</td><td class=\"n\">" << entry.warnings
        << "</td><td class=\"n\">" << entry.errors << "</td></tr>\n";
  }
  out << "</table>\n</body>\n</html>\n";
  return out.str();
}

std::string media_base_between(const std::string& page_folder, const std::string& annotation_folder) {
  namespace fs = std::filesystem;
  const auto folder = [](const std::string& name) {
    fs::path path = fs::absolute(name.empty() ? "." : name).lexically_normal();
    if (!path.has_filename() && path != path.root_path()) path = path.parent_path();  // "a/b/" is "a/b"
    return path;
  };
  const fs::path from = folder(page_folder), to = folder(annotation_folder);
  std::string way = to.lexically_relative(from).generic_string();
  if (way.empty()) way = to.generic_string();  // no relative way: the absolute one
  if (way == ".") return "";
  if (!way.ends_with('/')) way += '/';
  return url_path_encoded(way);
}

}  // namespace foon::annotate
