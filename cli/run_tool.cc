#include "cli/run_tool.h"

#include <csignal>
#include <cstdlib>
#include <iostream>

#include "foon/util/diagnostics.h"

namespace foon {

int run_tool(const std::string& tool, const std::function<int()>& body) {
  // Past a file size limit (ulimit -f) a write fails with EFBIG and is reported like a
  // full disk, instead of the signal ending the tool with no word.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << tool << ": error: " << e.message << "\nTry '" << tool << " --help'.\n";
    return exit_code::usage;
  } catch (const WriteError& e) {
    std::cerr << tool << ": error: " << e.what() << "\n";
    return exit_code::write_failed;
  } catch (const InputError& e) {
    std::cerr << format_diagnostic(tool, e.diagnostic()) << "\n";
    return exit_code::bad_input;
  } catch (const std::exception& e) {
    std::cerr << tool << ": error: internal error: " << e.what() << "\n";
    return exit_code::bad_input;
  }
}

namespace {
/// The text in single quotes for the shell.
std::string quoted(const std::string& text) {
  std::string result = "'";
  for (const char c : text) result += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return result + "'";
}
}  // namespace

void render_with_graphviz(const std::string& dot_path, const std::string& format) {
  if (std::system("command -v dot >/dev/null 2>&1") != 0) {
    throw WriteError("drawing needs Graphviz's dot (apt-get install graphviz)");
  }
  const std::string image = dot_path.substr(0, dot_path.size() - 4) + "." + format;
  const std::string command = "dot -T" + format + " " + quoted(dot_path) + " -o " + quoted(image);
  if (std::system(command.c_str()) != 0) throw WriteError("dot could not draw " + dot_path);
}

}  // namespace foon
