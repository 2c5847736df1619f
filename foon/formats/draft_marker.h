#pragma once
/// The mark of a subgraph made from a draft annotation (foon-annotate --drafts): a header
/// comment line, which every format keeps (text, JSON, pack) and every merge carries on, so
/// that foon-merge can refuse drafts unless told to take them (--drafts).

#include <string>
#include <string_view>
#include <vector>

namespace foon {

/// "# Draft:\t<what is still to complete>"
inline constexpr std::string_view draft_comment_prefix = "# Draft:";

/// Whether a FOON's header comments say it holds units of a draft.
inline bool is_draft_subgraph(const std::vector<std::string>& header_comments) {
  for (const auto& line : header_comments) {
    if (std::string_view(line).substr(0, draft_comment_prefix.size()) == draft_comment_prefix) return true;
  }
  return false;
}

}  // namespace foon
