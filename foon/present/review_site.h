#pragma once
/// What foon-annotate --serve serves, apart from the network: the review pages of a set of
/// annotation files, kept as the files are saved, their index, each page's version (which a
/// live page asks for to know when to update) and the local video files the annotations
/// name (any, or only those inside the annotations' folders: VideoReach). Requests are answered from a table of exact
/// paths made from the file names; any other path is 404, so no path a request makes up ("../", "%2e%2e", an absolute
/// one) reaches a file. review_server.h puts it on a socket.

#include <sys/types.h>

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/annotation/known_labels.h"
#include "foon/present/review_page.h"

namespace foon::annotate {

/// The annotation files a --serve operand names: a file itself; a folder, every *.yaml and
/// *.yml in it (not below), in name order, but labels.yaml (the corpus's labels file).
/// Throws InputError for an operand that does not exist, or a folder with no annotation.
std::vector<std::string> served_annotations(const std::vector<std::string>& operands);

/// The bytes a Range header asks for, of a file of `size` bytes: one range only
/// ("bytes=A-B", "bytes=A-", "bytes=-N"). nullopt when there is no header, or one this
/// answers with the whole file (several ranges, a unit not bytes, bad syntax); first >
/// last when it cannot be satisfied (416).
struct ByteRange {
  std::uint64_t first = 0, last = 0;
  friend bool operator==(const ByteRange&, const ByteRange&) = default;
};
std::optional<ByteRange> byte_range(std::string_view header, std::uint64_t size);

/// One answer: a text (a page, an index, a version, an error) or a part of a file.
struct SiteResponse {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
  std::string file;  ///< when not empty: the answer is this file's bytes from offset, length of them
  std::uint64_t offset = 0, length = 0, file_size = 0;
  bool no_store = true;  ///< pages change as the files are saved: never cached
};

/// Which of the video files the annotations name a site serves.
enum class VideoReach {
  /// Any: a server on a loopback address, for this machine's own user, who may keep the
  /// videos anywhere (an absolute path, "../clips/a.mp4").
  any_named,
  /// Only those inside a served annotation's folder (or below it), symbolic links resolved:
  /// a server others reach (--bind to another address) serves no other file of the machine
  /// that an annotation names, nor one a link leads out to.
  inside_folders,
};

class ReviewSite {
 public:
  /// log: where each file's diagnostics are written whenever it is read anew (stderr).
  ReviewSite(const std::vector<std::string>& files, LabelSources labels, DrawSvg draw, std::ostream* log,
             VideoReach videos = VideoReach::any_named);

  /// The answer to GET (or HEAD) of target (a request's path and query, as sent), with the
  /// request's Range header ("" for none). Every file is read again when it has changed.
  SiteResponse respond(std::string_view target, std::string_view range);

  /// The pages' paths ("/greek-salad.html"), in the order of the files.
  std::vector<std::string> page_paths() const;

 private:
  struct Served {
    std::string path;      ///< the file as given
    std::string url_name;  ///< its name without .yaml, percent-encoded: "/NAME.html"
    ReviewedFile now;
    std::optional<ReviewedFile> last_good;
    bool read = false;
    // What the file was when last read, to tell a save without reading it again.
    std::uint64_t size = 0, inode = 0;
    std::int64_t modified_ns = -1;
    std::uint64_t version = 0;
    std::string page;  ///< made when asked, until the file changes
    /// The last drawing dot made, and of what: drawn again as it is while its DOT is the
    /// same, and beside a version dot did not draw (it failed, or took too long).
    struct Drawing {
      ReviewedFile file;
      std::string dot, svg;
    };
    std::optional<Drawing> drawing;
  };
  void refresh(Served& served);
  const Annotation* drawn(const Served& served) const;
  std::optional<std::string> video_file(const Served& served) const;
  std::string video_url(const Served& served) const;
  SiteResponse page(Served& served);
  SiteResponse video(Served& served, std::string_view range);
  SiteResponse index();

  std::vector<Served> served_;
  VideoReach videos_;
  std::vector<std::string> folders_;  ///< inside_folders: the annotations' folders, links resolved
  LabelSources labels_;
  DrawSvg draw_;
  std::ostream* log_;
};

}  // namespace foon::annotate
