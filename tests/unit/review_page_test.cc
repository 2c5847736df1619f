// The review page's parts that need no browser: each unit's YAML lines, the YAML shown
// escaped with its problems, the player a source gets, a save that does not read drawn as
// before and marked old, and what foon-annotate --serve answers to a request's path and
// Range (tests/review/*_in_chromium.py try them in a browser).
#include "foon/present/review_page.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <memory>
#include <thread>

#include "foon/present/graphviz.h"
#include "foon/present/html.h"
#include "foon/present/review_site.h"
#include "foon/present/review_yaml.h"
#include "test_support.h"

namespace foon::annotate {
namespace {

std::string no_drawing(const std::string&) {
  return "<svg></svg>\n";
}

ReviewedFile reviewed(const std::string& text, const std::string& file = "a.yaml") {
  auto result = read_annotation(text, file);
  return {file, text, std::move(result.annotation), std::move(result.diagnostics)};
}

constexpr const char* three_units =
    "video: {id: eggs, source: clip.webm}\n"                             // 1
    "units:\n"                                                           // 2
    "  - motion: crack\n"                                                // 3
    "    start: \"0:01\"\n"                                              // 4
    "    inputs:\n"                                                      // 5
    "      - object: egg\n"                                              // 6
    "        # a comment inside\n"                                       // 7
    "        states: [whole]\n"                                          // 8
    "    outputs: [{object: egg, states: [cracked]}]\n"                  // 9
    "\n"                                                                 // 10
    "  # the next one\n"                                                 // 11
    "  - {motion: whisk, inputs: [{object: egg, states: [cracked]}],\n"  // 12
    "     outputs: [{object: egg, states: [beaten]}]}\n"                 // 13
    "  -\n"                                                              // 14
    "    motion: fry\n"                                                  // 15
    "    inputs: [{object: egg, states: [beaten]}]\n"                    // 16
    "    outputs: [{object: omelette, goal: true}]\n"                    // 17
    "    notes: >-\n"                                                    // 18
    "      a note\n"                                                     // 19
    "\n"                                                                 // 20
    "# the video's end\n";                                               // 21

TEST(UnitLineRanges, RunFromTheFirstKeyThroughTheUnitsIndentedLinesBlankAndCommentsAtTheEndLeftOut) {
  const auto file = reviewed(three_units);
  ASSERT_TRUE(file.annotation) << testing::messages(file.diagnostics)[0];
  EXPECT_EQ(unit_line_ranges(file.text, *file.annotation), (std::vector<LineRange>{{3, 9}, {12, 13}, {15, 19}}));
}

TEST(UnitLineRanges, TakeCarriageReturnsAndALastLineWithoutItsEnd) {
  const auto file = reviewed(
      "video: {id: a}\r\nunits:\r\n  - motion: cut\r\n    inputs: [{object: a}]\r\n"
      "    outputs: [{object: a, states: [cut]}]");
  ASSERT_TRUE(file.annotation) << testing::messages(file.diagnostics)[0];
  EXPECT_EQ(unit_line_ranges(file.text, *file.annotation), (std::vector<LineRange>{{3, 5}}));
  EXPECT_EQ(text_lines_of("a\r\nb\n").size(), 2u);
}

TEST(YamlListing, NumbersEveryLineEscapedWithItsProblemsAfterIt) {
  const std::string listing =
      yaml_listing("a: \"<script>x</script>\"\n\nb: '&'\n",
                   {{"a.yaml", 3, 4, Severity::warning, "'<b>' is odd"}, {"a.yaml", 9, 1, Severity::error, "past"}});
  EXPECT_EQ(listing,
            "<ol class=\"yaml\" id=\"yaml\">\n"
            "<li id=\"yaml-1\"><code>a: &quot;&lt;script&gt;x&lt;/script&gt;&quot;</code></li>\n"
            "<li id=\"yaml-2\"><code></code></li>\n"
            "<li id=\"yaml-3\" class=\"has-problem\"><code>b: &#39;&amp;&#39;</code>"
            "<div class=\"line-problem warning\">warning: &#39;&lt;b&gt;&#39; is odd</div></li>\n"
            "</ol>\n");
}

TEST(YoutubeId, IsTheVideosIdOfAYoutubePageAndNothingElse) {
  EXPECT_EQ(youtube_id("https://www.youtube.com/watch?v=dQw4w9WgXcQ"), "dQw4w9WgXcQ");
  EXPECT_EQ(youtube_id("https://www.youtube.com/watch?feature=share&v=ab-_9&t=3#x"), "ab-_9");
  EXPECT_EQ(youtube_id("http://youtu.be/ab12?t=4"), "ab12");
  EXPECT_EQ(youtube_id("https://m.youtube.com/shorts/ab12"), "ab12");
  EXPECT_EQ(youtube_id("https://www.youtube-nocookie.com/embed/ab12"), "ab12");
  for (const char* other :
       {"https://www.youtube.com/watch?v=x\"onload=\"alert(1)", "https://youtu.be/", "https://youtu.be?x",
        "https://evil.example/youtube.com/watch?v=ab12", "https://youtube.com.evil.example/watch?v=ab12",
        "javascript:alert(1)//youtu.be/ab", "clip.mp4", "https://www.youtube.com/watch?v=a%22b", ""}) {
    EXPECT_EQ(youtube_id(other), std::nullopt) << other;
  }
}

TEST(SafeLink, TakesASourceWithoutItsSchemeForAnotherHostNotAPathAndMakesNoLinkOfIt) {
  // What a browser reads as "//evil.example/x.mp4": another host, with the page's scheme.
  for (const char* elsewhere : {"//evil.example/x.mp4", "\\\\evil.example\\x.mp4", "/\\evil.example/x.mp4",
                                "\\/evil.example/x.mp4", " //evil.example/x.mp4", "\x01//evil.example/x.mp4",
                                "/\t/evil.example/x.mp4", "\n//evil.example/x.mp4", "//evil.example"}) {
    EXPECT_EQ(safe_link(elsewhere), std::nullopt) << elsewhere;
    EXPECT_FALSE(is_local_path(elsewhere)) << elsewhere;
    EXPECT_EQ(video_link_at(elsewhere, 1, 2), std::nullopt) << elsewhere;
  }
  for (const char* hidden : {" javascript:alert(1)", "java\tscript:alert(1)", "\tdata:text/html,x"}) {
    EXPECT_EQ(safe_link(hidden), std::nullopt) << hidden;
  }
  for (const char* path : {"clip.mp4", "videos/clip.mp4", "/videos/clip.mp4", "./x//y.mp4", "a\\b.mp4"}) {
    EXPECT_EQ(safe_link(path), path);
    EXPECT_TRUE(is_local_path(path)) << path;
  }
  for (const char* url : {"https://example.org/x.mp4", "HTTP://example.org/x.mp4"}) {
    EXPECT_EQ(safe_link(url), url);
    EXPECT_FALSE(is_local_path(url)) << url;
  }
}

TEST(ReviewPage, NeitherPlaysNorLinksAVideoNamedWithoutItsScheme) {
  const auto file = reviewed(
      "video: {id: v, source: '//evil.example/x.mp4'}\nunits: [{motion: cut, start: '0:01', inputs: [{object: a}], "
      "outputs: [{object: a, states: [cut]}]}]\n");
  ASSERT_TRUE(file.annotation) << testing::messages(file.diagnostics)[0];
  for (const auto& options : {ReviewPageOptions{}, ReviewPageOptions{.local_video_url = "/video/v.mp4"}}) {
    const std::string page = review_page(file, no_drawing, options);
    EXPECT_EQ(page.find("<video id"), std::string::npos);
    EXPECT_EQ(page.find("=\"//evil"), std::string::npos);  // in no src or href
    EXPECT_EQ(page.find("/video/v.mp4"), std::string::npos);
    EXPECT_NE(page.find(", video //evil.example/x.mp4: 1 unit"), std::string::npos);  // shown as written
  }
}

TEST(MediaBase, IsTheWayFromThePagesFolderToTheAnnotationsEncoded) {
  EXPECT_EQ(media_base_between("build/review", "videos_annotations"), "../../videos_annotations/");
  EXPECT_EQ(media_base_between("a/b/", "a/b"), "");
  EXPECT_EQ(media_base_between(".", "clips/my videos#1"), "clips/my%20videos%231/");
  EXPECT_EQ(media_base_between("", ""), "");
}

TEST(ReviewPage, PlaysAVideoFileThroughTheWayToItsAnnotationWithLinksAtItsTimes) {
  const auto file = reviewed(three_units);
  ASSERT_TRUE(file.annotation);
  const std::string page = review_page(file, no_drawing, {.media_base = "../v/"});
  EXPECT_NE(page.find("<video id=\"player\" controls preload=\"auto\" src=\"../v/clip.webm\"></video>"),
            std::string::npos);
  EXPECT_NE(page.find("<a data-unit=\"u0\" href=\"../v/clip.webm#t=1\">"), std::string::npos);
  EXPECT_NE(page.find("\"lines\":[3,9]"), std::string::npos);
  EXPECT_NE(page.find("<li id=\"yaml-21\"><code># the video&#39;s end</code></li>"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);  // YouTube's script is loaded for YouTube only
  EXPECT_EQ(page.find("youtube-player\""), std::string::npos);
  EXPECT_EQ(page.find("data-live"), std::string::npos);
  // Served: the server's URL of the file instead.
  const std::string served = review_page(file, no_drawing, {.local_video_url = "/video/a.webm"});
  EXPECT_NE(served.find("src=\"/video/a.webm\""), std::string::npos);
}

TEST(ReviewPage, GivesYoutubesPlayerOnlyAnIdOfSafeCharacters) {
  auto file = reviewed(
      "video: {id: v, source: 'https://www.youtube.com/watch?v=abc_-1'}\nunits: [{motion: cut, inputs: [{object: a}], "
      "outputs: [{object: a, states: [cut]}]}]\n");
  ASSERT_TRUE(file.annotation) << testing::messages(file.diagnostics)[0];
  EXPECT_NE(review_page(file, no_drawing).find("<div id=\"youtube-player\" data-youtube-id=\"abc_-1\">"),
            std::string::npos);
  file = reviewed(
      "video: {id: v, source: 'https://www.youtube.com/watch?v=a\"><script>'}\nunits: [{motion: cut, inputs: [{object: "
      "a}], outputs: [{object: a, states: [cut]}]}]\n");
  ASSERT_TRUE(file.annotation) << testing::messages(file.diagnostics)[0];
  const std::string page = review_page(file, no_drawing);
  EXPECT_EQ(page.find("youtube-player\""), std::string::npos);
  EXPECT_EQ(page.find("\"><script>"), std::string::npos);
}

TEST(ReviewDot, DrawsTheGoalGoldAndBold) {
  const auto file = reviewed(three_units);
  ASSERT_TRUE(file.annotation);
  const std::string dot = review_dot(*file.annotation);
  EXPECT_NE(dot.find("shape=ellipse, style=\"filled,bold\", fillcolor=\"#ffd54f\", label=\"omelette\"];"),
            std::string::npos)
      << dot;
  EXPECT_EQ(dot.find("fillcolor=\"#ffd54f\""), dot.rfind("fillcolor=\"#ffd54f\""));
}

TEST(ReviewPage, DrawsTheLastGoodVersionMarkedOldBesideTheProblemsOfABrokenSave) {
  const auto good = reviewed(three_units);
  const auto broken = reviewed(std::string(three_units) + "  - motion: stir\n    inputs: 3\n");
  ASSERT_FALSE(broken.annotation);
  const std::string page =
      review_page(broken, no_drawing, {.last_good = &good, .live_version_url = "/a.version", .version = "7"});
  EXPECT_NE(page.find("<body data-live=\"/a.version\" data-version=\"7\">"), std::string::npos);
  EXPECT_NE(page.find("<p id=\"stale\""), std::string::npos);
  EXPECT_NE(page.find("<figure id=\"drawing\" class=\"old\""), std::string::npos);
  EXPECT_NE(page.find("<li id=\"yaml-23\" class=\"has-problem\"><code>    inputs: 3</code>"
                      "<div class=\"line-problem error\">"),
            std::string::npos);
  EXPECT_NE(page.find("<b>fry</b>"), std::string::npos);  // the old steps
  // Never read well: its problems and its YAML, nothing drawn.
  const std::string alone = review_page(broken, no_drawing);
  EXPECT_EQ(alone.find("<figure"), std::string::npos);
  EXPECT_NE(alone.find("not valid, so not drawn"), std::string::npos);
  EXPECT_NE(alone.find("<li id=\"yaml-23\" class=\"has-problem\">"), std::string::npos);
}

/// A dot that never draws (it sleeps a minute), first on PATH while the test lasts; it
/// writes its process id to pid_file.
class SlowDot : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() / ("foon-slow-dot-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
    pid_file_ = folder_ / "pid";
    std::ofstream(folder_ / "dot") << "#!/bin/sh\necho $$ >'" << pid_file_.string() << "'\nexec sleep 60\n";
    std::filesystem::permissions(folder_ / "dot", std::filesystem::perms::owner_all);
    path_ = std::getenv("PATH") ? std::getenv("PATH") : "";
    ::setenv("PATH", (folder_.string() + ":" + path_).c_str(), 1);
  }
  void TearDown() override {
    ::setenv("PATH", path_.c_str(), 1);
    std::filesystem::remove_all(folder_);
  }
  /// Whether the dot that ran is gone (killed and waited for, not left running).
  bool dot_gone() const {
    std::ifstream in(pid_file_);
    pid_t pid = 0;
    if (!(in >> pid) || pid <= 0) return true;  // killed before it said its id
    return ::kill(pid, 0) != 0 && errno == ESRCH;
  }
  std::filesystem::path folder_, pid_file_;
  std::string path_;
};

/// The message draw throws, and how long it took.
std::pair<std::string, std::chrono::steady_clock::duration> draw_failure(const DrawLimits& limits) {
  const auto start = std::chrono::steady_clock::now();
  try {
    draw("digraph { a }", "svg", limits);
  } catch (const WriteError& error) {
    return {error.what(), std::chrono::steady_clock::now() - start};
  }
  return {"drawn", std::chrono::steady_clock::now() - start};
}

TEST_F(SlowDot, ReviewDrawingsTimeLimitKillsDotOnceItIsPast) {
  const auto [message, took] = draw_failure({.time = std::chrono::milliseconds(300)});
  EXPECT_EQ(message, "Graphviz's dot did not draw it within 300 ms, and was stopped");
  EXPECT_LT(took, std::chrono::seconds(5));
  EXPECT_TRUE(dot_gone());
}

TEST_F(SlowDot, ReviewDrawingIsGivenUpAtOnceWhenTheProgramStops) {
  std::atomic<bool> stop{false};
  std::thread signal([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop.store(true);
  });
  const auto [message, took] = draw_failure({.time = std::chrono::seconds(30), .stop = &stop});
  signal.join();
  EXPECT_EQ(message, "Graphviz's dot was stopped: the program is ending");
  EXPECT_LT(took, std::chrono::seconds(5));
  EXPECT_TRUE(dot_gone());
}

TEST(ByteRange, ReadsOneRangeOfBytes) {
  EXPECT_EQ(byte_range("bytes=0-", 100), (ByteRange{0, 99}));
  EXPECT_EQ(byte_range("bytes=10-19", 100), (ByteRange{10, 19}));
  EXPECT_EQ(byte_range("bytes=10-1000", 100), (ByteRange{10, 99}));
  EXPECT_EQ(byte_range("bytes=-10", 100), (ByteRange{90, 99}));
  EXPECT_EQ(byte_range("bytes=-1000", 100), (ByteRange{0, 99}));
  const auto unsatisfiable = byte_range("bytes=100-", 100);
  ASSERT_TRUE(unsatisfiable);
  EXPECT_GT(unsatisfiable->first, unsatisfiable->last);
  for (const char* whole : {"", "bytes=1-2,4-5", "items=0-1", "bytes=a-", "bytes=5-1", "bytes=-", "bytes=1"}) {
    EXPECT_EQ(byte_range(whole, 100), std::nullopt) << whole;
  }
}

class ReviewSiteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() / ("foon-site-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_ / "corpus");
    write("corpus/eggs.yaml", three_units);
    write("corpus/labels.yaml", "objects: {}\n");
    write("corpus/clip.webm", "0123456789");
    write("secret.txt", "secret");
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(folder_ / name, std::ios::binary) << text;
  }
  std::filesystem::path folder_;
};

TEST_F(ReviewSiteTest, ServesThePagesTheirVersionsAndVideosAndNothingElse) {
  const auto files = served_annotations({(folder_ / "corpus").string()});
  ASSERT_EQ(files, std::vector<std::string>{(folder_ / "corpus" / "eggs.yaml").string()});
  ReviewSite site(files, {}, no_drawing, nullptr);
  EXPECT_EQ(site.page_paths(), std::vector<std::string>{"/eggs.html"});
  EXPECT_EQ(site.respond("/eggs.version", "").body, "1\n");
  const auto page = site.respond("/eggs.html?x=1", "");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.body.find("src=\"/video/eggs.webm\""), std::string::npos);
  EXPECT_NE(site.respond("/", "").body.find("<a href=\"eggs.html\">eggs</a>"), std::string::npos);
  const auto part = site.respond("/video/eggs.webm", "bytes=2-4");
  EXPECT_EQ(std::tie(part.status, part.offset, part.length, part.file_size), std::tuple(206, 2u, 3u, 10u));
  EXPECT_EQ(part.file, (folder_ / "corpus" / "clip.webm").string());
  EXPECT_EQ(site.respond("/video/eggs.webm", "").status, 200);
  EXPECT_EQ(site.respond("/video/eggs.webm", "bytes=10-").status, 416);
  for (const char* target : {"/eggs.yaml", "/clip.webm", "/labels.html", "/../secret.txt", "/%2e%2e/secret.txt",
                             "/video/../secret.txt", "/video/%2e%2e%2fsecret.txt", "//secret.txt", "/etc/passwd",
                             "/eggs.html/", "/EGGS.html", "eggs.html", "", "/video/eggs.mp4"}) {
    const auto answer = site.respond(target, "");
    EXPECT_EQ(answer.status, 404) << target;
    EXPECT_TRUE(answer.file.empty()) << target;
  }
}

TEST_F(ReviewSiteTest, ReadsASaveAnewAndKeepsTheLastGoodVersionOfABrokenOne) {
  const std::string path = (folder_ / "corpus" / "eggs.yaml").string();
  ReviewSite site({path}, {}, no_drawing, nullptr);
  EXPECT_EQ(site.respond("/eggs.version", "").body, "1\n");
  EXPECT_EQ(site.respond("/eggs.version", "").body, "1\n");  // not saved: the same
  write("corpus/eggs.yaml", std::string(three_units) + "  - motion: stir\n    inputs: 3\n");
  EXPECT_EQ(site.respond("/eggs.version", "").body, "2\n");
  const auto page = site.respond("/eggs.html", "").body;
  EXPECT_NE(page.find("<figure id=\"drawing\" class=\"old\""), std::string::npos);
  EXPECT_NE(page.find("src=\"/video/eggs.webm\""), std::string::npos);  // the last good version's video
  std::filesystem::remove(path);
  EXPECT_EQ(site.respond("/eggs.version", "").body, "3\n");
  EXPECT_NE(site.respond("/eggs.html", "").body.find("class=\"old\""), std::string::npos);
}

TEST_F(ReviewSiteTest, ServedToOthersServesOnlyTheVideosInsideTheAnnotationsFoldersLinksResolved) {
  write("outside.mp4", "not for the network");
  std::filesystem::create_directories(folder_ / "corpus" / "clips");
  write("corpus/clips/inside.mp4", "0123");
  std::filesystem::create_symlink(folder_ / "outside.mp4", folder_ / "corpus" / "out-link.mp4");
  std::filesystem::create_symlink("clips/inside.mp4", folder_ / "corpus" / "in-link.mp4");
  const std::vector<std::pair<std::string, std::string>> sources = {{"beside", "clip.webm"},
                                                                    {"below", "clips/inside.mp4"},
                                                                    {"linked-inside", "in-link.mp4"},
                                                                    {"up", "../outside.mp4"},
                                                                    {"absolute", (folder_ / "outside.mp4").string()},
                                                                    {"down-and-up", "clips/../../outside.mp4"},
                                                                    {"linked-out", "out-link.mp4"}};
  std::vector<std::string> files;
  for (const auto& [name, source] : sources) {
    write("corpus/" + name + ".yaml", "video: {id: " + name + ", source: '" + source +
                                          "'}\nunits: [{motion: cut, inputs: [{object: a}], outputs: [{object: a, "
                                          "states: [cut]}]}]\n");
    files.push_back((folder_ / "corpus" / (name + ".yaml")).string());
  }
  ReviewSite on_loopback(files, {}, no_drawing, nullptr);
  ReviewSite to_others(files, {}, no_drawing, nullptr, VideoReach::inside_folders);
  for (const auto& [name, source] : sources) {
    const std::string extension = std::filesystem::path(source).extension().string();
    const auto near = on_loopback.respond("/video/" + name + extension, "");
    EXPECT_EQ(near.status, 200) << name;
    const auto far = to_others.respond("/video/" + name + extension, "");
    const bool inside = name == "beside" || name == "below" || name == "linked-inside";
    EXPECT_EQ(far.status, inside ? 200 : 403) << name;
    if (inside) {
      EXPECT_EQ(far.file, std::filesystem::canonical(near.file).string()) << name;
    } else {
      EXPECT_TRUE(far.file.empty()) << name;
      EXPECT_EQ(far.body, "403: a server others can reach serves only the videos inside its annotations' folders\n");
    }
  }
}

TEST_F(ReviewSiteTest, ADrawingNotMadeIsAProblemOfItsPageBesideTheLastDrawingMade) {
  // dot draws each version but those with a unit 'toast' (as a time limit would stop it).
  int drawings = 0;
  const DrawSvg draw = [&](const std::string& dot) -> std::string {
    ++drawings;
    if (dot.find("toast") != std::string::npos)
      throw WriteError("Graphviz's dot did not draw it within 10 s, and was stopped");
    return "<svg>drawing " + std::to_string(drawings) + "</svg>\n";
  };
  const std::string path = (folder_ / "corpus" / "eggs.yaml").string();
  ReviewSite site({path}, {}, draw, nullptr);
  EXPECT_NE(site.respond("/eggs.html", "").body.find("<svg>drawing 1</svg>"), std::string::npos);
  const std::string toast =
      "  - {motion: toast, inputs: [{object: omelette}], outputs: [{object: omelette, states: [toasted]}]}\n";
  write("corpus/eggs.yaml", std::string(three_units) + toast);
  const auto page = site.respond("/eggs.html", "");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.body.find("<p id=\"stale\" class=\"stale\" role=\"status\">The file as it is now was not drawn: "
                           "Graphviz&#39;s dot did not draw it within 10 s, and was stopped. The drawing and the "
                           "steps are of an earlier version, and are old.</p>"),
            std::string::npos);
  EXPECT_NE(page.body.find("<figure id=\"drawing\" class=\"old\""), std::string::npos);
  EXPECT_NE(page.body.find("<svg>drawing 1</svg>"), std::string::npos);
  EXPECT_EQ(drawings, 2);
  site.respond("/eggs.html", "");
  EXPECT_EQ(drawings, 2);  // not tried again until the file changes
  // Never drawn: its steps and problems, no drawing.
  ReviewSite fresh({path}, {}, draw, nullptr);
  const auto alone = fresh.respond("/eggs.html", "");
  EXPECT_EQ(alone.status, 200);
  EXPECT_NE(alone.body.find("The file as it is now was not drawn: Graphviz&#39;s dot did not draw it within 10 s, "
                            "and was stopped.</p>"),
            std::string::npos);
  EXPECT_EQ(alone.body.find("<figure"), std::string::npos);
  EXPECT_NE(alone.body.find("<b>toast</b>"), std::string::npos);
  // Mended, drawn anew.
  write("corpus/eggs.yaml", three_units);
  EXPECT_EQ(site.respond("/eggs.html", "").body.find("class=\"old\""), std::string::npos);
}

/// What f returns, run on a thread of its own; should it block opening the FIFO (the
/// failure this guards against), a writer opens the FIFO after 5 s, so that the test fails
/// instead of hanging.
template <class F>
auto unless_blocked_by(const std::filesystem::path& fifo, F f) {
  auto result = std::async(std::launch::async, std::move(f));
  if (result.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
    ADD_FAILURE() << "blocked opening the FIFO " << fifo;
    const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (writer >= 0) ::close(writer);
  }
  return result.get();
}

TEST_F(ReviewSiteTest, AFifoPutInAnAnnotationsPlaceIsAProblemOfItsPageAloneAndIsNeverOpened) {
  // A FIFO among the folder's files from the start: not served, and the corpus's labels
  // (the rest of the folder, which each page is checked against) are read without it.
  const auto piped = folder_ / "corpus" / "piped.yaml";
  ASSERT_EQ(::mkfifo(piped.c_str(), 0600), 0);
  write("corpus/toast.yaml",
        "video: {id: toast}\nunits: [{motion: toast, inputs: [{object: bread}], outputs: [{object: bread, states: "
        "[toasted]}]}]\n");
  const auto eggs = folder_ / "corpus" / "eggs.yaml";
  const auto files = served_annotations({(folder_ / "corpus").string()});
  EXPECT_EQ(files, (std::vector<std::string>{eggs.string(), (folder_ / "corpus" / "toast.yaml").string()}));
  const auto site = unless_blocked_by(
      piped, [&] { return std::make_unique<ReviewSite>(files, LabelSources{}, no_drawing, nullptr); });
  EXPECT_EQ(site->respond("/eggs.version", "").body, "1\n");
  // The annotation replaced by a FIFO: its page says so beside its last drawing, and the
  // other pages answer.
  std::filesystem::remove(eggs);
  ASSERT_EQ(::mkfifo(eggs.c_str(), 0600), 0);
  EXPECT_EQ(unless_blocked_by(eggs, [&] { return site->respond("/eggs.version", "").body; }), "2\n");
  const auto page = site->respond("/eggs.html", "");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.body.find("line 0</a>: is a FIFO, not a regular file</li>"), std::string::npos);
  EXPECT_NE(page.body.find("<figure id=\"drawing\" class=\"old\""), std::string::npos);
  EXPECT_EQ(site->respond("/toast.html", "").status, 200);
  EXPECT_NE(site->respond("/", "").body.find("1 error"), std::string::npos);
}

TEST_F(ReviewSiteTest, ServesAFoldersYamlAndYmlFilesAsItsHelpSaysButTheLabelsFile) {
  for (const char* name : {"corpus/b.yml", "corpus/c.YAML", "corpus/d.Yml", "corpus/e.yaml.txt"}) write(name, "x");
  const auto folder = folder_ / "corpus";
  EXPECT_EQ(served_annotations({folder.string()}),
            (std::vector<std::string>{(folder / "b.yml").string(), (folder / "eggs.yaml").string()}));
}

TEST_F(ReviewSiteTest, ServesNoOperandThatDoesNotExistNorAFolderWithoutAnnotations) {
  EXPECT_THROW(served_annotations({(folder_ / "nonexistent.yaml").string()}), InputError);
  std::filesystem::create_directories(folder_ / "empty");
  write("empty/labels.yaml", "objects: {}\n");
  EXPECT_THROW(served_annotations({(folder_ / "empty").string()}), InputError);
}

}  // namespace
}  // namespace foon::annotate
