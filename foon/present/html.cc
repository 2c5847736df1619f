#include "foon/present/html.h"

#include <algorithm>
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

namespace {

/// The URL as a browser reads it (the URL standard): spaces and control characters at its
/// ends cut, tabs and line breaks anywhere dropped, and '\\' read as '/', as an http or
/// file URL reads it.
std::string as_a_browser_reads(std::string_view url) {
  while (!url.empty() && static_cast<unsigned char>(url.front()) <= ' ') url.remove_prefix(1);
  while (!url.empty() && static_cast<unsigned char>(url.back()) <= ' ') url.remove_suffix(1);
  std::string read;
  for (const char c : url) {
    if (c == '\t' || c == '\n' || c == '\r') continue;
    read += c == '\\' ? '/' : c;
  }
  return read;
}

bool is_http(const std::string& read) {
  const std::string lower = to_lower(read);
  return lower.starts_with("http://") || lower.starts_with("https://");
}

}  // namespace

std::optional<std::string> safe_link(std::string_view url) {
  const std::string read = as_a_browser_reads(url);
  if (is_http(read)) return std::string(url);
  // "//host/clip.mp4" (or "\\host\clip.mp4") is no path: it names another host, with the
  // page's own scheme (a page served over http fetches http://host/clip.mp4). Not a link.
  if (read.starts_with("//")) return std::nullopt;
  // A relative path: no scheme before the first '/', '?' or '#'.
  const auto colon = read.find(':');
  const auto end = read.find_first_of("/?#");
  if (!read.empty() && (colon == std::string::npos || (end != std::string::npos && end < colon))) {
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

std::optional<std::string> youtube_id(std::string_view source) {
  const std::string url = to_lower(source);
  std::size_t at = 0;
  for (const char* scheme : {"https://", "http://"}) {
    if (url.rfind(scheme, 0) == 0) at = std::string_view(scheme).size();
  }
  if (at == 0) return std::nullopt;
  const std::size_t host_end = std::min(url.find_first_of("/?#", at), url.size());
  const std::string host = url.substr(at, host_end - at);
  const std::string_view rest = source.substr(host_end);
  const std::string_view path = rest.substr(0, rest.find_first_of("?#"));
  std::string id;
  if (host == "youtu.be") {
    if (path.size() > 1) id = path.substr(1);
  } else if (host == "youtube.com" || host == "www.youtube.com" || host == "m.youtube.com" ||
             host == "www.youtube-nocookie.com") {
    for (const std::string_view prefix : {"/embed/", "/shorts/", "/live/"}) {
      if (path.starts_with(prefix)) id = path.substr(prefix.size());
    }
    if (path == "/watch") {
      // The query's v=, among its other parameters.
      std::string_view query = rest.substr(path.size());
      if (!query.empty() && query[0] == '?') query.remove_prefix(1);
      query = query.substr(0, query.find('#'));
      while (!query.empty()) {
        const std::string_view parameter = query.substr(0, query.find('&'));
        if (parameter.starts_with("v=")) id = parameter.substr(2);
        query.remove_prefix(std::min(query.size(), parameter.size() + 1));
      }
    }
  }
  if (id.empty() || id.size() > 64) return std::nullopt;
  for (const char c : id) {
    const bool allowed =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    if (!allowed) return std::nullopt;
  }
  return id;
}

bool is_local_path(std::string_view source) {
  return safe_link(source) && !is_http(as_a_browser_reads(source));
}

std::string url_path_encoded(std::string_view path) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string out;
  for (const char c : path) {
    const auto byte = static_cast<unsigned char>(c);
    const bool kept = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '.' || c == '_' || c == '~' || c == '/';
    if (kept) {
      out += c;
    } else {
      out += '%';
      out += hex[byte >> 4];
      out += hex[byte & 15];
    }
  }
  return out;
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
