#include "foon/present/graphviz.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "foon/util/diagnostics.h"
#include "foon/util/file_bytes.h"

extern char** environ;

namespace foon {

namespace {

/// Runs dot with these arguments, and waits for it: whether it ran and succeeded.
bool run_dot(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "dot");
  std::vector<char*> argv;
  for (auto& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  pid_t child = 0;
  int status = 0;
  return posix_spawnp(&child, "dot", nullptr, nullptr, argv.data(), environ) == 0 &&
         waitpid(child, &status, 0) == child && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

std::string draw(const std::string& dot, const std::string& format) {
  // The DOT and the picture go through files of a private folder: dot reads all its input
  // before it writes, and no pipe can fill up.
  std::string folder_template = (std::filesystem::temp_directory_path() / "foon-dot-XXXXXX").string();
  if (mkdtemp(folder_template.data()) == nullptr) throw WriteError("cannot make a folder for Graphviz's dot");
  const std::filesystem::path folder = folder_template;
  const std::string input = (folder / "in.dot").string(), output = (folder / "out").string();
  std::ofstream(input, std::ios::binary) << dot;
  bool ran = run_dot({"-T" + format, input, "-o", output});
  std::string error, picture;
  if (ran) {
    const auto bytes = FileBytes::open(output, error);
    ran = bytes != nullptr;
    if (ran) picture = bytes->view();
  }
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
  if (!ran) throw WriteError("drawing needs Graphviz's dot, which did not run (Debian's package graphviz)");
  return picture;
}

std::string picture_path(const std::string& dot_path, const std::string& format) {
  return std::filesystem::path(dot_path).replace_extension(format).string();
}

}  // namespace foon
