#pragma once
/// foon-annotate --serve: the review pages of annotation files on an HTTP server of their
/// own (Boost.Beast over Boost.Asio, header-only, one thread), which live pages poll, so
/// that a page follows its file as it is saved (review_site.h says what is served).

#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "foon/annotation/known_labels.h"

namespace foon::annotate {

struct ServeOptions {
  std::vector<std::string> files;  ///< the annotations (served_annotations of the operands)
  std::string address = "127.0.0.1";
  std::uint16_t port = 0;  ///< 0: a free one
  LabelSources labels;     ///< what each file's labels are checked against
  /// The most a page's drawing may take (dot runs on the one thread that answers every
  /// page): a drawing not made in time is a problem of its page, beside its last drawing.
  std::chrono::milliseconds draw_time = std::chrono::seconds(10);
};

/// The problem with an address to bind to, or nullopt when it is an IPv4 or IPv6 address.
std::optional<std::string> bind_address_problem(const std::string& address);

/// Serves until SIGINT or SIGTERM (which kill a drawing's dot under way, not wait for it),
/// then closes the socket and returns 0. Pages are drawn by Graphviz's dot (graphviz.h),
/// each within options.draw_time. On an address other than loopback, only the videos
/// inside the annotations' folders are served (VideoReach::inside_folders). The first line
/// on out is "serving http://ADDRESS:PORT/" (flushed); each file's diagnostics go to log
/// whenever it is read anew. Throws WriteError when the address and port cannot be had.
int serve_reviews(const ServeOptions& options, std::ostream& out, std::ostream& log);

}  // namespace foon::annotate
