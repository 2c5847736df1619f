#include "cli/run_tool.h"

#include <csignal>
#include <iostream>

#include "foon/util/atomic_file.h"
#include "foon/util/diagnostics.h"
#include "foon/util/file_bytes.h"

namespace foon {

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
