#include "foon/present/html.h"

#include <cmath>
#include <cstdio>

#include "foon/core/demonstration.h"
#include "foon/util/text_util.h"

namespace foon {

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string json_for_script(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    // In JSON, '<' and the two separators stand only inside strings, where \u escapes mean
    // the same characters.
    if (json[i] == '<') {
      out += "\\u003c";
    } else if (json.compare(i, 3, "\xE2\x80\xA8") == 0 || json.compare(i, 3, "\xE2\x80\xA9") == 0) {
      out += json[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";
      i += 2;
    } else {
      out += json[i];
    }
  }
  return out;
}

std::optional<std::string> safe_link(std::string_view url) {
  const std::string lower = to_lower(url);
  if (lower.rfind("http://", 0) == 0 || lower.rfind("https://", 0) == 0) return std::string(url);
  // A relative path: no scheme before the first '/', '?' or '#'.
  const auto colon = url.find(':');
  const auto end = url.find_first_of("/?#");
  if (!url.empty() && (colon == std::string_view::npos || (end != std::string_view::npos && end < colon))) {
    return std::string(url);
  }
  return std::nullopt;
}

bool is_video_file(std::string_view source) {
  std::string path = to_lower(source.substr(0, source.find_first_of("?#")));
  for (const char* extension : {".mp4", ".webm", ".ogv", ".ogg", ".mov", ".m4v"}) {
    if (path.ends_with(extension)) return true;
  }
  return false;
}

std::optional<std::string> video_link_at(std::string_view source, double start, std::optional<double> end) {
  auto link = safe_link(source);
  if (!link) return std::nullopt;
  const std::string lower = to_lower(*link);
  const bool youtube = lower.find("youtube.com/") != std::string::npos || lower.find("youtu.be/") != std::string::npos;
  if (youtube) {
    const auto fragment = link->find('#');
    if (fragment != std::string::npos) link->erase(fragment);
    *link += (link->find('?') == std::string::npos ? "?" : "&");
    *link += "t=" + std::to_string(static_cast<long>(std::floor(start)));
    return link;
  }
  if (is_video_file(*link)) {
    const auto fragment = link->find('#');
    if (fragment != std::string::npos) link->erase(fragment);
    *link += "#t=" + seconds_text(start) + (end ? "," + seconds_text(*end) : "");
  }
  return link;
}

}  // namespace foon
