#include "present/graphviz.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "foon/util/diagnostics.h"

extern char** environ;

namespace foon {

std::string draw_svg(const std::string& dot) {
  // The DOT and the SVG go through files of a private folder: dot reads all its input
  // before it writes, and no pipe can fill up.
  std::string folder_template = (std::filesystem::temp_directory_path() / "foon-dot-XXXXXX").string();
  if (mkdtemp(folder_template.data()) == nullptr) throw WriteError("cannot make a folder for Graphviz's dot");
  const std::filesystem::path folder = folder_template;
  const std::string input = (folder / "in.dot").string(), output = (folder / "out.svg").string();
  std::ofstream(input, std::ios::binary) << dot;
  std::string format = "-Tsvg", out_option = "-o";
  std::string program = "dot";
  char* argv[] = {program.data(),
                  format.data(),
                  const_cast<char*>(input.c_str()),
                  out_option.data(),
                  const_cast<char*>(output.c_str()),
                  nullptr};
  pid_t child = 0;
  int status = 0;
  const bool ran = posix_spawnp(&child, "dot", nullptr, nullptr, argv, environ) == 0 &&
                   waitpid(child, &status, 0) == child && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::ostringstream svg;
  if (ran) svg << std::ifstream(output, std::ios::binary).rdbuf();
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
  if (!ran) throw WriteError("drawing needs Graphviz's dot, which did not run (Debian's package graphviz)");
  return svg.str();
}

}  // namespace foon
