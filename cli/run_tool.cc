#include "cli/run_tool.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <iostream>

#include "foon/util/atomic_file.h"
#include "foon/util/diagnostics.h"
#include "foon/util/file_bytes.h"

namespace foon {

namespace {

/// A standard descriptor the caller closed (`<&-`, `>&-`) is held by /dev/null opened the
/// other way round, so that no file the tool opens takes its number: "-" would read that
/// file, or standard output be written into it. Used, it fails with EBADF, as the closed
/// descriptor would ("cannot read standard input: Bad file descriptor").
void hold_closed_standard_descriptors() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    const int held = ::open("/dev/null", fd == 0 ? O_WRONLY : O_RDONLY);
    if (held >= 0 && held != fd) {
      ::dup2(held, fd);
      ::close(held);
    }
  }
}

}  // namespace

int run_tool(const std::string& tool, const std::function<int()>& body) {
  // Past a file size limit (ulimit -f) a write fails with EFBIG and is reported like a
  // full disk, instead of the signal ending the tool with no word.
  std::signal(SIGXFSZ, SIG_IGN);
  // A pipe or FIFO whose reader has gone: the write fails with EPIPE and is reported (exit
  // 4, temporaries removed), instead of the signal ending the tool with no word.
  std::signal(SIGPIPE, SIG_IGN);
  // Interrupted, a tool leaves no temporary file; a mapped input truncated under it is a
  // diagnostic, not a SIGBUS (the library leaves both to its programs).
  remove_temporaries_on_signals();
  report_truncated_mappings();
  hold_closed_standard_descriptors();
  try {
    const int status = body();
    // What was printed reached standard output only if the flush does: a closed one, or a
    // pipe whose reader has gone (`| head`), fails the run as it fails any other output.
    if (!std::cout.flush()) {
      std::cerr << tool << ": error: cannot write to standard output\n";
      return exit_code::write_failed;
    }
    return status;
  } catch (const UsageError& e) {
    std::cerr << tool << ": error: " << e.message << "\nTry '" << tool << " --help'.\n";
    return exit_code::usage;
  } catch (const RequestError& e) {
    std::cerr << tool << ": error: " << e.what() << "\nTry '" << tool << " --help'.\n";
    return exit_code::usage;
  } catch (const WriteError& e) {
    std::cerr << tool << ": error: " << e.what() << "\n";
    return exit_code::write_failed;
  } catch (const InputError& e) {
    std::cerr << format_diagnostic(tool, e.diagnostic()) << "\n";
    return exit_code::bad_input;
  } catch (const std::bad_alloc&) {
    std::cerr << tool << ": error: out of memory: the inputs need more than this machine has\n";
    return exit_code::bad_input;
  } catch (const std::length_error& e) {  // one of a FOON's own limits (4 GiB of labels, ...)
    std::cerr << tool << ": error: " << e.what() << "\n";
    return exit_code::bad_input;
  } catch (const std::exception& e) {
    std::cerr << tool << ": error: internal error (a bug in " << tool
              << ", not in the input: please report it): " << e.what() << "\n";
    return exit_code::internal;
  }
}

}  // namespace foon
