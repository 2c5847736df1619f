#include "cli/command_line.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <deque>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/run_tool.h"
#include "foon/util/cores.h"
#include "foon/util/text_util.h"

namespace foon::cli {

namespace {

/// Thrown by an option's take to end the parse with TEXT on standard output.
struct Answered {
  std::string text;
};

constexpr std::size_t help_width = 90;
constexpr std::size_t help_column = 25;

/// "a, b or c".
std::string one_of(const std::vector<std::string>& values) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i) {
    text += values[i];
    if (i + 2 < values.size()) text += ", ";
    if (i + 2 == values.size()) text += " or ";
  }
  return text;
}

std::string single_quoted(const std::string& text) {
  std::string result = "'";
  for (const char c : text) result += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return result + "'";
}

/// TEXT's words from column START to the help's width; a newline in TEXT starts a line.
std::string wrapped(const std::string& text, std::size_t start, std::size_t column) {
  std::string out;
  std::size_t at = start;
  std::istringstream lines(text);
  std::string line;
  bool first_line = true;
  while (std::getline(lines, line)) {
    if (!first_line) {
      out += "\n" + std::string(column, ' ');
      at = column;
    }
    first_line = false;
    std::istringstream words(line);
    std::string word;
    bool line_start = true;
    while (words >> word) {
      if (!line_start && at + 1 + word.size() > help_width) {
        out += "\n" + std::string(column, ' ');
        at = column;
        line_start = true;
      }
      if (!line_start) {
        out += ' ';
        ++at;
      }
      out += word;
      at += word.size();
      line_start = false;
    }
  }
  return out;
}

}  // namespace

/// One option as the help and the completion see it.
struct OptionEntry {
  std::vector<std::string> names;  // "-o", "--output"
  std::string value_name;          // "FILE"; empty for a flag
  std::string help;
  std::string heading = {};
  Choice choice = {};
  Completes completes = Completes::nothing;
  bool optional_value = false;  // a flag that may take "=value"
};

struct CommandLine::Table {
  explicit Table(ToolText tool_text) : text(std::move(tool_text)), app(text.name) {}
  ToolText text;
  CLI::App app;
  std::vector<OptionEntry> entries;
  std::string current_heading = "Options";
  std::string operand_name;
  std::function<std::string()> appendix;
  std::deque<std::string> flag_values;  // CLI11 writes a flag's "=value" here
  std::vector<std::function<void()>> after_parse;

  OptionEntry& add(const std::string& names, const std::string& value_name, const std::string& help) {
    OptionEntry entry;
    for (auto& name : split(names, ',')) entry.names.push_back(std::string(trim(name)));
    entry.value_name = value_name;
    entry.help = help;
    entry.heading = current_heading;
    entries.push_back(std::move(entry));
    return entries.back();
  }

  /// Every option: the tool's, then --help and --version (the constructor's), last under
  /// the last heading.
  std::vector<OptionEntry> all_entries() const {
    std::vector<OptionEntry> all = entries;
    for (OptionEntry built_in : {OptionEntry{{"-h", "--help"}, "", "print this help and exit"},
                                 OptionEntry{{"--version"}, "", "print the version and exit"}}) {
      built_in.heading = current_heading;
      all.push_back(std::move(built_in));
    }
    return all;
  }

  std::vector<std::string> option_names() const {
    std::vector<std::string> names;
    for (const auto& entry : all_entries()) names.insert(names.end(), entry.names.begin(), entry.names.end());
    return names;
  }
};

namespace {

void check_choice(const Choice& choice, const std::string& value) {
  if (choice.values.empty() || std::find(choice.values.begin(), choice.values.end(), value) != choice.values.end()) {
    return;
  }
  const std::string guess = closest_match(value, choice.values);
  std::string message = "unknown " + choice.noun + " '" + value + "'; ";
  message += guess.empty() ? "expected " + one_of(choice.values) : "did you mean '" + guess + "'?";
  if (!choice.hint.empty()) message += " (" + choice.hint + ")";
  throw UsageError{message};
}

}  // namespace

CommandLine::CommandLine(ToolText text) : table_(std::make_unique<Table>(std::move(text))) {
  CLI::App& app = table_->app;
  app.set_help_flag();
  app.allow_extras();  // an unknown option is reported here, with "did you mean"
  app.add_flag_function("-h,--help", [this](std::int64_t) { answer(help()); })->trigger_on_parse();
  app.add_flag_function("--version", [this](std::int64_t) { answer(table_->text.name + " " + version() + "\n"); })
      ->trigger_on_parse();
  app.add_flag_function("--bash-completion", [this](std::int64_t) { answer(bash_completion()); })->trigger_on_parse();
}

CommandLine::~CommandLine() = default;

void CommandLine::heading(const std::string& title) {
  table_->current_heading = title;
}

void CommandLine::option(const std::string& names, const std::string& value_name, const std::string& help,
                         std::function<void(const std::string&)> take, Completes completes) {
  table_->add(names, value_name, help).completes = completes;
  table_->app
      .add_option(names,
                  [take = std::move(take)](const CLI::results_t& values) {
                    for (const auto& value : values) take(value);
                    return true;
                  })
      ->type_size(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->trigger_on_parse();
}

void CommandLine::option(const std::string& names, const std::string& value_name, const std::string& help,
                         const Choice& choice, std::function<void(const std::string&)> take) {
  option(
      names, value_name, help,
      [choice, take = std::move(take)](const std::string& value) {
        check_choice(choice, value);
        take(value);
      },
      Completes::nothing);
  table_->entries.back().choice = choice;
}

void CommandLine::option(const std::string& names, const std::string& value_name, const std::string& help,
                         std::string& target, Completes completes) {
  option(
      names, value_name, help, [&target](const std::string& value) { target = value; }, completes);
}

void CommandLine::flag(const std::string& names, const std::string& help, std::function<void(const std::string&)> take,
                       const Choice& choice, const std::string& default_value) {
  OptionEntry& entry = table_->add(names, "", help);
  if (choice.values.empty()) {
    table_->app.add_flag_function(names, [take = std::move(take)](std::int64_t) { take(""); })->trigger_on_parse();
    return;
  }
  // A flag with "=value": CLI11 keeps the value, which is checked and handed over after
  // the parse (nothing depends on its order).
  entry.choice = choice;
  entry.optional_value = true;
  std::string& value = table_->flag_values.emplace_back();
  CLI::Option* option = table_->app.add_flag(names + "{" + default_value + "}", value);
  table_->after_parse.push_back([option, &value, choice, take = std::move(take)] {
    if (option->count() == 0) return;
    check_choice(choice, value);
    take(value);
  });
}

void CommandLine::flag(const std::string& names, const std::string& help, bool& target) {
  flag(names, help, [&target](const std::string&) { target = true; });
}

void CommandLine::operands(const std::string& name, std::vector<std::string>& target) {
  table_->operand_name = name;
  table_->app.add_option(name, target);
}

void CommandLine::help_appendix(std::function<std::string()> text) {
  table_->appendix = std::move(text);
}

void CommandLine::answer(const std::string& text) {
  throw Answered{text};
}

bool CommandLine::parse(int argc, const char* const* argv) {
  CLI::App& app = table_->app;
  // CLI11 takes "--output=" with nothing after the '=' as "--output" alone, whose value is
  // then the next word: `--output=$OUT` with OUT unset would write over the next operand.
  for (int i = 1; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word == "--") break;
    if (word.size() > 3 && word.substr(0, 2) == "--" && word.back() == '=' && word.find('=') == word.size() - 1) {
      throw UsageError{"option " + std::string(word.substr(0, word.size() - 1)) + " is given an empty value ('" +
                       std::string(word) + "'); give it one, or leave the option out"};
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const Answered& answered) {
    std::cout << answered.text;
    return false;
  } catch (const CLI::ArgumentMismatch& e) {
    // "--output: 1 required TEXT missing", and the like: the option is named first.
    const std::string what = e.what();
    throw UsageError{"option " + what.substr(0, what.find(':')) + " needs a value"};
  } catch (const CLI::ParseError& e) {
    throw UsageError{e.what()};
  }
  for (const std::string& word : app.remaining()) {
    if (word == "--") continue;  // CLI11 keeps the end of the options among the extras
    if (word.size() < 2 || word[0] != '-') {
      throw UsageError{table_->operand_name.empty() ? "unexpected argument '" + word + "'; this tool takes only options"
                                                    : "unexpected argument '" + word + "'"};
    }
    const std::string name = word.substr(0, word.find('='));
    const std::string guess = closest_match(name, table_->option_names());
    throw UsageError{"unknown option '" + name + "'" + (guess.empty() ? "" : "; did you mean '" + guess + "'?")};
  }
  for (const auto& step : table_->after_parse) step();
  return true;
}

std::string CommandLine::help() const {
  std::string out = table_->text.usage + "\n" + table_->text.about;
  std::string heading;
  auto entry_line = [](const OptionEntry& entry) {
    const bool short_first = entry.names.front().size() == 2;
    std::string line = short_first ? "  " + entry.names.front() : "      " + entry.names.front();
    for (std::size_t i = 1; i < entry.names.size(); ++i) line += ", " + entry.names[i];
    if (!entry.value_name.empty()) line += " " + entry.value_name;
    if (entry.optional_value) line += "[=" + join(entry.choice.values, "|") + "]";
    return line;
  };
  for (const auto& entry : table_->all_entries()) {
    if (entry.heading != heading) {
      heading = entry.heading;
      out += "\n" + heading + ":\n";
    }
    std::string line = entry_line(entry);
    if (line.size() + 2 > help_column) {
      out += line + "\n" + std::string(help_column, ' ');
    } else {
      out += line + std::string(help_column - line.size(), ' ');
    }
    out += wrapped(entry.help, help_column, help_column) + "\n";
  }
  if (table_->appendix) out += "\n" + table_->appendix();
  out += "\nExit status:\n" + table_->text.exit_status;
  return out;
}

std::string CommandLine::bash_completion() const {
  std::string function = "_" + table_->text.name;
  std::replace(function.begin(), function.end(), '-', '_');
  std::string choices, files, folders, words;
  std::string optional_values;
  for (const auto& entry : table_->all_entries()) {
    const std::string pattern = join(entry.names, "|");
    for (const auto& name : entry.names) {
      if (name.size() > 2) words += (words.empty() ? "" : " ") + name;
    }
    if (entry.optional_value) {
      optional_values += "      " + pattern + ") COMPREPLY=($(compgen -W " +
                         single_quoted(join(entry.choice.values, " ")) + " -- \"$cur\")); return ;;\n";
    } else if (!entry.choice.values.empty()) {
      choices += "    " + pattern + ") COMPREPLY=($(compgen -W " + single_quoted(join(entry.choice.values, " ")) +
                 " -- \"$cur\")); return ;;\n";
    } else if (entry.value_name.empty()) {
      continue;
    } else if (entry.completes == Completes::file) {
      files += (files.empty() ? "" : "|") + pattern;
    } else if (entry.completes == Completes::folder) {
      folders += (folders.empty() ? "" : "|") + pattern;
    } else {
      choices += "    " + pattern + ") COMPREPLY=(); return ;;\n";
    }
  }
  std::string script = "# bash completion for " + table_->text.name + " (written by " + table_->text.name +
                       " --bash-completion)\n" + function + "() {\n" +
                       "  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} optional=\n";
  // "--stats=j": bash splits the word at '=', so the option is two words back.
  script += "  if [ \"$cur\" = = ]; then cur=; optional=1\n";
  script += "  elif [ \"$prev\" = = ]; then prev=${COMP_WORDS[COMP_CWORD-2]}; optional=1; fi\n";
  if (!optional_values.empty())
    script += "  if [ -n \"$optional\" ]; then\n    case $prev in\n" + optional_values + "    esac\n  fi\n";
  script += "  case $prev in\n" + choices;
  if (!files.empty()) script += "    " + files + ") COMPREPLY=($(compgen -f -- \"$cur\")); return ;;\n";
  if (!folders.empty()) script += "    " + folders + ") COMPREPLY=($(compgen -d -- \"$cur\")); return ;;\n";
  script += "  esac\n";
  script +=
      "  case $cur in\n    -*) COMPREPLY=($(compgen -W " + single_quoted(words) + " -- \"$cur\")); return ;;\n  esac\n";
  script += table_->operand_name.empty() ? "  COMPREPLY=()\n" : "  COMPREPLY=($(compgen -f -- \"$cur\"))\n";
  script += "}\ncomplete -o filenames -F " + function + " " + table_->text.name + "\n";
  return script;
}

void CommandLine::jobs(const std::string& help, std::function<void(std::size_t)> take) {
  option(
      "-j,--jobs", "N", help,
      [take = std::move(take)](const std::string& text) { take(whole_number("--jobs", text, 1, most_threads)); },
      Completes::nothing);
}

std::size_t whole_number(const std::string& option, const std::string& text, std::size_t smallest,
                         std::size_t largest) {
  std::size_t value = 0;
  bool fits = !text.empty() && text.size() <= 20 && text.find_first_not_of("0123456789") == std::string::npos;
  for (std::size_t i = 0; fits && i < text.size(); ++i) {
    const auto digit = static_cast<std::size_t>(text[i] - '0');
    fits = digit <= largest && value <= (largest - digit) / 10;  // value * 10 + digit <= largest, no overflow
    value = value * 10 + digit;
  }
  if (!fits || value < smallest) {
    throw UsageError{"option " + option + " needs a whole number from " + std::to_string(smallest) + " to " +
                     std::to_string(largest) + ", not '" + text + "'"};
  }
  return value;
}

double seconds(const std::string& option, const std::string& text, double largest) {
  const auto point = text.find('.');
  const std::string whole = text.substr(0, point);
  const std::string fraction = point == std::string::npos ? "" : text.substr(point + 1);
  const auto digits_only = [](const std::string& part) {
    return part.find_first_not_of("0123456789") == std::string::npos;
  };
  // Digits on at least one side of the point, and not so many before it (leading zeros
  // aside) that the value overflows a clock.
  const auto significant = whole.find_first_not_of('0');
  const std::size_t whole_digits = significant == std::string::npos ? 0 : whole.size() - significant;
  const bool decimal =
      digits_only(whole) && digits_only(fraction) && !(whole.empty() && fraction.empty()) && whole_digits <= 9;
  const double value = decimal ? std::strtod(text.c_str(), nullptr) : 0;
  if (!decimal || value > largest) {
    std::ostringstream most;
    most << std::fixed << std::setprecision(0) << largest;
    throw UsageError{"option " + option + " needs a number of seconds from 0 to " + most.str() +
                     " in decimal digits, not '" + text + "'"};
  }
  return value;
}

const char* version() {
  return FOON_VERSION;
}

}  // namespace foon::cli
