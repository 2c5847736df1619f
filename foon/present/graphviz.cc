#include "foon/present/graphviz.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <vector>

#include "foon/util/diagnostics.h"
#include "foon/util/file_bytes.h"

extern char** environ;

namespace foon {

namespace {

/// "10 s", "250 ms".
std::string duration_text(std::chrono::milliseconds time) {
  return time.count() % 1000 == 0 ? std::to_string(time.count() / 1000) + " s" : std::to_string(time.count()) + " ms";
}

/// Waits for the child within the limits, polling: "" when it ended (its status in
/// status), else why it was killed (and it is waited for).
std::string wait_within(pid_t child, int& status, const DrawLimits& limits) {
  const auto deadline = std::chrono::steady_clock::now() + limits.time;
  while (true) {
    const pid_t ended = waitpid(child, &status, WNOHANG);
    if (ended == child) return "";
    if (ended < 0 && errno != EINTR)
      return std::string("Graphviz's dot could not be waited for: ") + std::strerror(errno);
    std::string killed;
    if (limits.stop && limits.stop->load()) {
      killed = "Graphviz's dot was stopped: the program is ending";
    } else if (limits.time.count() > 0 && std::chrono::steady_clock::now() >= deadline) {
      killed = "Graphviz's dot did not draw it within " + duration_text(limits.time) + ", and was stopped";
    }
    if (!killed.empty()) {
      kill(child, SIGKILL);
      while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
      }
      return killed;
    }
    // A signal ends the pause early (and one that stops the program sets `stop`).
    const timespec pause{0, 5'000'000};
    nanosleep(&pause, nullptr);
  }
}

/// Runs dot with these arguments, and waits for it: "" when it ran and succeeded, else
/// what went wrong, in words that tell a missing dot from one that crashed or failed.
std::string run_dot(std::vector<std::string> arguments, const DrawLimits& limits) {
  arguments.insert(arguments.begin(), "dot");
  std::vector<char*> argv;
  argv.reserve(arguments.size() + 1);
  for (auto& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  pid_t child = 0;
  if (const int spawned = posix_spawnp(&child, "dot", nullptr, nullptr, argv.data(), environ); spawned != 0) {
    return "drawing needs Graphviz's dot, which did not run (" + std::string(std::strerror(spawned)) +
           "; Debian's package graphviz)";
  }
  int status = 0;
  if (limits.time.count() > 0 || limits.stop) {
    if (std::string stopped = wait_within(child, status, limits); !stopped.empty()) return stopped;
  } else {
    while (waitpid(child, &status, 0) != child) {
      if (errno != EINTR) return std::string("Graphviz's dot could not be waited for: ") + std::strerror(errno);
    }
  }
  if (WIFSIGNALED(status)) {
    const int signal_number = WTERMSIG(status);
    return "Graphviz's dot crashed drawing it (signal " + std::to_string(signal_number) + ", " +
           strsignal(signal_number) + (signal_number == SIGKILL ? ": killed, out of memory or by a limit" : "") +
           "); nothing is written";
  }
  if (WEXITSTATUS(status) != 0) {
    return "Graphviz's dot failed drawing it (exit status " + std::to_string(WEXITSTATUS(status)) +
           ", its message above); nothing is written";
  }
  return "";
}

}  // namespace

std::string draw(const std::string& dot, const std::string& format, const DrawLimits& limits) {
  // The DOT and the picture go through files of a private folder: dot reads all its input
  // before it writes, and no pipe can fill up.
  std::string folder_template = (std::filesystem::temp_directory_path() / "foon-dot-XXXXXX").string();
  if (mkdtemp(folder_template.data()) == nullptr) throw WriteError("cannot make a folder for Graphviz's dot");
  const std::filesystem::path folder = folder_template;
  const std::string input = (folder / "in.dot").string(), output = (folder / "out").string();
  std::ofstream(input, std::ios::binary) << dot;
  std::string failure = run_dot({"-T" + format, input, "-o", output}, limits);
  std::string picture;
  if (failure.empty()) {
    std::string error;
    const auto bytes = FileBytes::open(output, error);
    if (bytes) {
      picture = bytes->view();
    } else {
      failure = "Graphviz's dot wrote no picture (" + error + "); nothing is written";
    }
  }
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
  if (!failure.empty()) throw WriteError(failure);
  return picture;
}

std::string picture_path(const std::string& dot_path, const std::string& format) {
  return std::filesystem::path(dot_path).replace_extension(format).string();
}

}  // namespace foon
