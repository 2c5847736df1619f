#pragma once
/// Texts put into HTML pages (the review pages): everything from a file anyone may write
/// is escaped, and only links that cannot run code are made links.

#include <optional>
#include <string>
#include <string_view>

namespace foon {

/// Text for an HTML element or a quoted attribute: & < > " ' escaped.
std::string html_escape(std::string_view text);

/// JSON for a <script type="application/json"> island: every '<' written \u003c, so that
/// no label ends the script or opens a comment or a script inside it ("<!--<script>" would
/// make the parser swallow the page's own script), and U+2028 and U+2029 written \u2028 and
/// \u2029, which a JavaScript string literal cannot hold as they are.
std::string json_for_script(const std::string& json);

/// The URL when it is safe as a link's href (http, https, or a path with no scheme), else
/// nullopt: "javascript:", "data:" and the like are never links, and neither is a URL
/// without its scheme ("//host/clip.mp4", "\\host\clip.mp4"), which a browser takes for
/// another host, not a path. Read as a browser reads it: blanks and control characters at
/// its ends, tabs and line breaks within it, do not hide a scheme or a host.
std::optional<std::string> safe_link(std::string_view url);

/// A link to the video at a time: a YouTube page gets t=SECONDS; a video file, the media
/// fragment #t=START,END. nullopt when the source is no safe link.
std::optional<std::string> video_link_at(std::string_view source, double start, std::optional<double> end);

/// Whether the source is a video file a page can play (.mp4, .webm, .ogv, .ogg, .mov, .m4v).
bool is_video_file(std::string_view source);

/// The video's id when the source is a video page of YouTube (https://www.youtube.com/watch?v=ID,
/// youtu.be/ID, /embed/ID, /shorts/ID), for its embedded player; nullopt for any other
/// source, and for an id of other characters than letters, digits, '-' and '_'.
std::optional<std::string> youtube_id(std::string_view source);

/// Whether the source names a file by a path (relative or absolute): a safe link, not http(s).
bool is_local_path(std::string_view source);

/// A path as a URL's path: every byte but letters, digits, "-._~/" percent-encoded
/// ("my videos/a#1.mp4" -> "my%20videos/a%231.mp4").
std::string url_path_encoded(std::string_view path);

}  // namespace foon
