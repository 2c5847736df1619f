#include "foon/present/review_site.h"

#include <sys/stat.h>

#include <algorithm>
#include <charconv>
#include <exception>
#include <filesystem>
#include <ostream>
#include <set>

#include "foon/present/html.h"
#include "foon/util/file_bytes.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace fs = std::filesystem;

namespace {

/// *.yaml and *.yml, as written (".YAML" is no annotation of a corpus, which make and the
/// corpus's labels read as *.yaml), but the labels file.
bool is_annotation_name(const fs::path& path) {
  const std::string extension = path.extension().string();
  return (extension == ".yaml" || extension == ".yml") && path.filename() != "labels.yaml";
}

/// The source with its fragment and query cut off: the file's path.
std::string path_of(std::string_view source) {
  return std::string(source.substr(0, source.find_first_of("?#")));
}

const char* video_type(const std::string& extension) {
  if (extension == ".webm") return "video/webm";
  if (extension == ".ogv" || extension == ".ogg") return "video/ogg";
  if (extension == ".mov") return "video/quicktime";
  return "video/mp4";  // .mp4, .m4v
}

SiteResponse text_response(int status, const char* type, std::string body) {
  SiteResponse response;
  response.status = status;
  response.content_type = type;
  response.body = std::move(body);
  return response;
}

SiteResponse not_found() {
  return text_response(404, "text/plain; charset=utf-8", "404: not one of the served pages or videos\n");
}

/// At most this many bytes answer one range, so that a player's "bytes=0-" of a large video
/// is read a part at a time (it asks for the rest as it plays).
constexpr std::uint64_t most_range_bytes = std::uint64_t{4} << 20;

}  // namespace

std::vector<std::string> served_annotations(const std::vector<std::string>& operands) {
  std::vector<std::string> files;
  for (const auto& operand : operands) {
    std::error_code error;
    if (fs::is_directory(operand, error)) {
      std::vector<std::string> found;
      for (const auto& entry : fs::directory_iterator(operand, error)) {
        if (entry.is_regular_file(error) && is_annotation_name(entry.path())) found.push_back(entry.path().string());
      }
      if (found.empty())
        throw InputError({operand, 0, 0, Severity::error, "a folder with no annotation (*.yaml, *.yml) to serve"});
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(operand, error)) {
      files.push_back(operand);
    } else {
      throw InputError({operand, 0, 0, Severity::error, "no such file or folder to serve"});
    }
  }
  return files;
}

std::optional<ByteRange> byte_range(std::string_view header, std::uint64_t size) {
  if (!header.starts_with("bytes=")) return std::nullopt;
  std::string_view spec = header.substr(6);
  if (spec.find(',') != std::string_view::npos) return std::nullopt;
  const auto dash = spec.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  const auto number = [](std::string_view text) -> std::optional<std::uint64_t> {
    std::uint64_t value = 0;
    if (text.empty()) return std::nullopt;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
  };
  const std::string_view from = spec.substr(0, dash), to = spec.substr(dash + 1);
  if (from.empty()) {  // the last N bytes
    const auto count = number(to);
    if (!count) return std::nullopt;
    if (*count == 0 || size == 0) return ByteRange{1, 0};
    return ByteRange{size - std::min(*count, size), size - 1};
  }
  const auto first = number(from);
  if (!first) return std::nullopt;
  std::uint64_t last = size == 0 ? 0 : size - 1;
  if (!to.empty()) {
    const auto given = number(to);
    if (!given || *given < *first) return std::nullopt;
    last = std::min(*given, last);
  }
  if (*first >= size) return ByteRange{1, 0};
  return ByteRange{*first, last};
}

ReviewSite::ReviewSite(const std::vector<std::string>& files, LabelSources labels, DrawSvg draw, std::ostream* log,
                       VideoReach videos)
    : videos_(videos), labels_(std::move(labels)), draw_(std::move(draw)), log_(log) {
  std::set<std::string> names;
  for (const auto& file : files) {
    if (videos_ == VideoReach::inside_folders) {
      std::error_code error;
      const fs::path folder = fs::canonical(fs::absolute(file, error).parent_path(), error);
      if (!error) folders_.push_back(folder.string());
    }
    Served served;
    served.path = file;
    // Each page is named by its file (which stays when the video id is edited), made
    // unique when two folders hold files of one name.
    std::string name = url_path_encoded(fs::path(file).stem().string());
    for (int n = 2; !names.insert(name).second; ++n)
      name = url_path_encoded(fs::path(file).stem().string()) + "-" + std::to_string(n);
    served.url_name = name;
    served_.push_back(std::move(served));
  }
  for (auto& served : served_) refresh(served);
}

std::vector<std::string> ReviewSite::page_paths() const {
  std::vector<std::string> paths;
  for (const auto& served : served_) paths.push_back("/" + served.url_name + ".html");
  return paths;
}

void ReviewSite::refresh(Served& served) {
  struct stat status {};
  const bool exists = ::stat(served.path.c_str(), &status) == 0;
  const std::int64_t modified = exists ? std::int64_t{status.st_mtim.tv_sec} * 1000000000 + status.st_mtim.tv_nsec : -1;
  const auto size = exists ? static_cast<std::uint64_t>(status.st_size) : 0;
  const auto inode = exists ? static_cast<std::uint64_t>(status.st_ino) : 0;
  if (served.read && modified == served.modified_ns && size == served.size && inode == served.inode) return;
  served.modified_ns = modified;
  served.size = size;
  served.inode = inode;
  std::string error;
  // A regular file only: a FIFO put in the file's place would block the server's one
  // thread, and every page with it; it is a problem of this page alone.
  const auto bytes = FileBytes::open_regular(served.path, error, FileBytes::most_small);
  ReviewedFile now{served.path, bytes ? std::string(bytes->view()) : std::string(), std::nullopt, {}};
  if (bytes) {
    std::vector<Diagnostic> corpus_problems;  // said once, when the folder is first read
    const KnownLabels& known = labels_.of(now.file, corpus_problems);
    auto result = read_annotation(now.text, now.file, known);
    now.annotation = std::move(result.annotation);
    now.diagnostics = std::move(result.diagnostics);
    if (log_)
      for (const auto& d : corpus_problems) *log_ << format_diagnostic("foon-annotate", d) << "\n";
  } else {
    now.diagnostics.push_back({served.path, 0, 0, Severity::error, error});
  }
  if (served.read && now.text == served.now.text && now.diagnostics == served.now.diagnostics) return;  // touched only
  if (log_) {
    for (const auto& d : now.diagnostics) *log_ << format_diagnostic("foon-annotate", d) << "\n";
    log_->flush();
  }
  served.now = std::move(now);
  if (served.now.annotation) served.last_good = served.now;
  served.read = true;
  ++served.version;
  served.page.clear();
}

const Annotation* ReviewSite::drawn(const Served& served) const {
  if (served.now.annotation) return &*served.now.annotation;
  if (served.last_good && served.last_good->annotation) return &*served.last_good->annotation;
  return nullptr;
}

std::optional<std::string> ReviewSite::video_file(const Served& served) const {
  const Annotation* annotation = drawn(served);
  if (!annotation || annotation->sources.empty()) return std::nullopt;
  const std::string& source = annotation->sources.front();
  if (!is_video_file(source) || !is_local_path(source)) return std::nullopt;
  fs::path path = path_of(source);
  if (path.is_relative()) path = fs::path(served.path).parent_path() / path;
  return path.string();
}

std::string ReviewSite::video_url(const Served& served) const {
  const auto file = video_file(served);
  if (!file) return "";
  return "/video/" + served.url_name + to_lower(fs::path(*file).extension().string());
}

SiteResponse ReviewSite::page(Served& served) {
  if (served.page.empty()) {
    ReviewPageOptions options;
    options.local_video_url = video_url(served);
    if (!served.now.annotation && served.last_good) options.last_good = &*served.last_good;
    options.live_version_url = "/" + served.url_name + ".version";
    options.version = std::to_string(served.version);
    // Drawn here, so that a drawing dot does not make (a failure, the server's time limit)
    // is a problem of this page, beside the last drawing it made.
    if (const ReviewedFile* to_draw = served.now.annotation ? &served.now : options.last_good) {
      std::string dot = review_dot(*to_draw->annotation);
      if (!served.drawing || served.drawing->dot != dot) {
        try {
          std::string svg = draw_(dot);
          served.drawing = Served::Drawing{*to_draw, std::move(dot), std::move(svg)};
        } catch (const std::exception& error) {
          options.drawing_problem = error.what();
          options.last_good = served.drawing ? &served.drawing->file : nullptr;
        }
      }
    }
    // The page draws nothing new: what it draws was drawn above.
    const auto drawn = [&](const std::string& dot) {
      return served.drawing && served.drawing->dot == dot ? served.drawing->svg : draw_(dot);
    };
    served.page = review_page(served.now, drawn, options);
  }
  return text_response(200, "text/html; charset=utf-8", served.page);
}

SiteResponse ReviewSite::video(Served& served, std::string_view range) {
  auto file = video_file(served);
  std::error_code error;
  if (!file || !fs::is_regular_file(*file, error)) return not_found();
  const std::string type = video_type(to_lower(fs::path(*file).extension().string()));
  if (videos_ == VideoReach::inside_folders) {
    // The file itself, every link on the way resolved, is what is served (and opened).
    const fs::path real = fs::canonical(*file, error);
    if (error) return not_found();
    const bool inside = std::any_of(folders_.begin(), folders_.end(), [&](const std::string& folder) {
      const fs::path way = real.lexically_relative(folder);
      return !way.empty() && *way.begin() != "..";
    });
    if (!inside) {
      return text_response(403, "text/plain; charset=utf-8",
                           "403: a server others can reach serves only the videos inside its annotations' folders\n");
    }
    file = real.string();
  }
  const std::uint64_t size = fs::file_size(*file, error);
  if (error) return not_found();
  SiteResponse response;
  response.content_type = type;
  response.no_store = false;
  response.file = *file;
  response.file_size = size;
  response.length = size;
  if (const auto wanted = byte_range(range, size)) {
    if (wanted->first > wanted->last) {
      response.status = 416;
      response.file.clear();
      return response;
    }
    response.status = 206;
    response.offset = wanted->first;
    response.length = std::min(wanted->last - wanted->first + 1, most_range_bytes);
  }
  return response;
}

SiteResponse ReviewSite::index() {
  std::vector<ReviewEntry> entries;
  for (auto& served : served_) {
    refresh(served);
    ReviewEntry entry{served.url_name + ".html", served.path, 0, count_errors(served.now.diagnostics),
                      count_warnings(served.now.diagnostics)};
    if (const Annotation* annotation = drawn(served)) {
      entry.units = annotation->units.size();
      entry.title = annotation->title.empty() ? annotation->video_id : annotation->title;
    }
    entries.push_back(std::move(entry));
  }
  return text_response(200, "text/html; charset=utf-8", review_index(entries));
}

SiteResponse ReviewSite::respond(std::string_view target, std::string_view range) {
  // The path alone, as sent: never decoded, so that it can only be one of the table's.
  const std::string_view path = target.substr(0, target.find('?'));
  try {
    if (path == "/") return index();
    for (auto& served : served_) {
      const std::string base = "/" + served.url_name;
      if (path == base + ".html") {
        refresh(served);
        return page(served);
      }
      if (path == base + ".version") {
        refresh(served);
        return text_response(200, "text/plain; charset=utf-8", std::to_string(served.version) + "\n");
      }
      const std::string video = video_url(served);
      if (!video.empty() && path == video) return this->video(served, range);
    }
  } catch (const std::exception& error) {
    // A page that cannot be drawn (no Graphviz): said, and the server goes on.
    return text_response(500, "text/plain; charset=utf-8", std::string("500: ") + error.what() + "\n");
  }
  return not_found();
}

}  // namespace foon::annotate
