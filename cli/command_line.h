#pragma once
/// The one command-line parser of the three tools: each tool declares its options once, in
/// a table of calls to this class, and gets from that table the parsing (by CLI11), the
/// usage errors, --help, --version and the bash completion script.
///
/// The conventions, the same in every tool: `--opt value`, `--opt=value`, `-o value`,
/// `-ovalue`, short flags together (`-qf json`), `--` ends the options, "-" is standard
/// input, a repeated option that takes one value keeps the last, a misspelt option or
/// value gets "did you mean". Values are handed over in command-line order, so that an
/// option may qualify the one before it (foon-retrieve's --goal and --state).

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace foon::cli {

/// What the help says around the option table.
struct ToolText {
  std::string name;         ///< "foon-merge"
  std::string usage;        ///< the usage lines, each starting with the tool's name
  std::string about;        ///< what the tool does: paragraphs, already wrapped
  std::string exit_status;  ///< the "Exit status:" section's lines, already wrapped
};

/// The values an option takes, for checking them and for completing them.
struct Choice {
  std::string noun;                 ///< "format": "unknown format 'x'; expected a or b"
  std::vector<std::string> values;  ///< every value it accepts
  std::string hint;                 ///< said after the error in brackets, if any
};

/// What the shell completes after an option: a file, a folder or nothing (a label, a number).
enum class Completes { file, folder, nothing };

class CommandLine {
 public:
  explicit CommandLine(ToolText text);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  /// The options declared after this are listed under TITLE in the help ("Options" first).
  void heading(const std::string& title);

  /// An option with a value ("-o,--output"): take gets each value, in order. NAME is the
  /// value's name in the help ("FILE").
  void option(const std::string& names, const std::string& value_name, const std::string& help,
              std::function<void(const std::string&)> take, Completes completes = Completes::file);
  /// An option whose value is one of CHOICE's: anything else is a usage error.
  void option(const std::string& names, const std::string& value_name, const std::string& help, const Choice& choice,
              std::function<void(const std::string&)> take);
  /// An option with a value kept in TARGET (the last one given).
  void option(const std::string& names, const std::string& value_name, const std::string& help, std::string& target,
              Completes completes = Completes::file);
  /// A flag ("-q,--quiet"), which may also be given a CHOICE as "--flag=value" (take gets
  /// the value, or DEFAULT_VALUE without one).
  void flag(const std::string& names, const std::string& help, std::function<void(const std::string&)> take,
            const Choice& choice = {}, const std::string& default_value = "");
  void flag(const std::string& names, const std::string& help, bool& target);
  /// "-j,--jobs N", the number of threads of every tool that has one: a whole number from
  /// 1 to most_threads (foon/util/cores.h); take gets it.
  void jobs(const std::string& help, std::function<void(std::size_t)> take);
  /// The words that are not options, in order (NAME for the help: "FILE").
  void operands(const std::string& name, std::vector<std::string>& target);
  /// Text printed after the option table in --help (foon-retrieve's methods).
  void help_appendix(std::function<std::string()> text);

  /// Parses the command line. Returns false when it was answered already (--help,
  /// --version, --bash-completion, or an option that calls answer()); throws UsageError.
  bool parse(int argc, const char* const* argv);
  /// Called by an option's take to end the parse: TEXT is printed and parse returns false.
  [[noreturn]] static void answer(const std::string& text);

  std::string help() const;
  std::string bash_completion() const;

 private:
  struct Table;
  std::unique_ptr<Table> table_;
};

/// An option's whole number: decimal digits only, from smallest to largest. Anything else
/// (a sign, a fraction, hex, a number past largest, which would otherwise wrap around) is
/// a UsageError that names the option.
std::size_t whole_number(const std::string& option, const std::string& text, std::size_t smallest, std::size_t largest);
/// An option's number of seconds: decimal digits with an optional fraction ("2", "0.5"),
/// at most largest; no sign, exponent, "nan" or "inf". Else a UsageError that names the
/// option.
double seconds(const std::string& option, const std::string& text, double largest);

/// The version every tool prints (the CMake project's).
const char* version();

}  // namespace foon::cli
