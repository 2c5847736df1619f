#include "present/graphviz.h"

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

std::string draw_svg(const std::string& dot) {
  // The DOT and the SVG go through files of a private folder: dot reads all its input
  // before it writes, and no pipe can fill up.
  std::string folder_template = (std::filesystem::temp_directory_path() / "foon-dot-XXXXXX").string();
  if (mkdtemp(folder_template.data()) == nullptr) throw WriteError("cannot make a folder for Graphviz's dot");
  const std::filesystem::path folder = folder_template;
  const std::string input = (folder / "in.dot").string(), output = (folder / "out.svg").string();
  std::ofstream(input, std::ios::binary) << dot;
  bool ran = run_dot({"-Tsvg", input, "-o", output});
  std::string error, svg;
  if (ran) {
    const auto bytes = FileBytes::open(output, error);
    ran = bytes != nullptr;
    if (ran) svg = bytes->view();
  }
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
  if (!ran) throw WriteError("drawing needs Graphviz's dot, which did not run (Debian's package graphviz)");
  return svg;
}

void render_file(const std::string& dot_path, const std::string& format) {
  const std::string image = dot_path.substr(0, dot_path.size() - 4) + "." + format;
  if (!run_dot({"-T" + format, dot_path, "-o", image})) {
    throw WriteError("dot could not draw " + dot_path + " (drawing needs Graphviz's dot: Debian's package graphviz)");
  }
}

}  // namespace foon
