#include "foon/query/output_names.h"

#include <cctype>
#include <map>

#include "foon/util/atomic_file.h"
#include "foon/util/diagnostics.h"

namespace foon::retrieve {

std::string file_name_part(const std::string& label) {
  std::string name;
  for (const char c : label) {
    if (c == '/') {
      name += "%2F";
    } else if (c == '%') {
      name += "%25";
    } else {
      name += c;
    }
  }
  return name;
}

std::string output_stem(const std::string& folder, search::Method method, const std::string& goal_name) {
  std::string upper = search::method_info(method).name;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return folder + "/output_" + upper + "_" + file_name_part(goal_name);
}

std::string held_by(const std::string& goal_name, search::Method method) {
  std::string held = "'";
  held += goal_name;
  held += "' by ";
  held += search::method_info(method).name;
  return held;
}

void NamedOutputs::add(std::string path, std::string text, std::string held) {
  files.emplace_back(std::move(path), std::move(text));
  holds.push_back(std::move(held));
}

void NamedOutputs::write() const {
  std::map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto [at, added] = first.emplace(files[i].first, i);
    if (added) continue;
    throw WriteError("cannot write " + files[i].first + ": it would hold both " + holds[at->second] + " and " +
                     holds[i] + "; nothing is written (rename one of the goals)");
  }
  write_files_atomically(files);
}

}  // namespace foon::retrieve
