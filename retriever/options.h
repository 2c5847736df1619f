#pragma once
/// foon-retrieve's command line: its option table (cli/command_line.h) and the library
/// requests it makes of them.

#include <optional>
#include <string>
#include <vector>

#include "foon/present/tree_outputs.h"
#include "foon/query/retrieval_inputs.h"
#include "foon/query/search_request.h"

namespace foon::retrieve {

inline constexpr const char* tool = "foon-retrieve";

/// What the command line asks for.
struct Arguments {
  RetrievalFiles files;
  std::vector<GoalRequest> goals;  ///< --goal, each with its qualifiers
  SearchRequest search;            ///< checked()
  TreeOutputRequest output;        ///< check()ed with the search
  /// -j: how many (goal, method) answers are searched at once (set once parsed: by -j, or
  /// the default, which depends on --substitute).
  std::optional<std::size_t> threads;
};

/// The command line, checked (nothing is opened); nullopt when it was answered already
/// (--help, --version, --method list). Throws UsageError, or RequestError for what the
/// library's requests refuse.
std::optional<Arguments> parse_arguments(int argc, char** argv);

}  // namespace foon::retrieve
