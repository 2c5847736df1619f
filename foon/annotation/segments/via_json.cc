// VIA 3 projects (the VGG Image Annotator's video projects): temporal segments.

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "foon/annotation/segments/segment_readers.h"
#include "foon/formats/detail/json_locator.h"
#include "foon/formats/label_rule.h"
#include "foon/util/text_util.h"

namespace foon::annotate {

namespace {

using json = nlohmann::json;

/// A JSON pointer's part: '~' and '/' escaped (RFC 6901).
std::string pointer_part(const std::string& key) {
  std::string part;
  for (const char c : key) {
    if (c == '~')
      part += "~0";
    else if (c == '/')
      part += "~1";
    else
      part.push_back(c);
  }
  return part;
}

/// "/metadata/1_abc/z" as a reader reads it: "$.metadata.1_abc.z".
std::string path_text(const std::string& pointer) {
  std::string path = "$";
  for (const auto& part : split(pointer.substr(pointer.empty() ? 0 : 1), '/')) {
    if (!pointer.empty()) path += "." + part;
  }
  return path;
}

/// A number of seconds as written in a draft: the shortest text that reads as it again.
std::string seconds_text(double seconds) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, seconds, std::chars_format::fixed);
  return error == std::errc() ? std::string(buffer, end) : std::string();
}

/// The names an attribute holding what a segment is about goes by, most telling first.
const std::vector<std::string> narration_names = {"narration", "action", "activity", "label", "description", "text"};

class ViaReader {
 public:
  ViaReader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  SegmentsRead read() {
    result_.format = "VIA 3 project";
    json document;
    try {
      document = json::parse(text_);
    } catch (const json::parse_error& e) {
      result_.diagnostics.push_back(json_syntax_error(text_, file_, e.byte, e.what()));
      return std::move(result_);
    } catch (const json::exception& e) {
      result_.diagnostics.push_back(json_syntax_error(text_, file_, 0, e.what()));
      return std::move(result_);
    }
    locator_.emplace(text_);
    for (auto& duplicate : duplicate_key_errors(*locator_, file_)) result_.diagnostics.push_back(std::move(duplicate));
    if (!document.is_object() || !document.contains("metadata") || !document.contains("file") ||
        !document.contains("view")) {
      error("", "a JSON file that is no VIA 3 project: it needs 'file', 'view' and 'metadata'");
      return std::move(result_);
    }
    for (const char* key : {"file", "view", "metadata"}) {
      if (!document[key].is_object()) error(std::string("/") + key, std::string("'") + key + "' must be an object");
    }
    if (!result_.diagnostics.empty()) return std::move(result_);
    read_files(document["file"]);
    if (document.contains("attribute") && document["attribute"].is_object()) attributes_ = document["attribute"];
    const json& views = document["view"];
    for (const auto& [key, metadata] : document["metadata"].items()) read_segment(key, metadata, views);
    if (result_.segments.empty() && result_.diagnostics.empty()) {
      error("/metadata", "the VIA project holds no temporal segment (metadata with z: [start, end] and no xy)");
    }
    return std::move(result_);
  }

 private:
  void error(const std::string& pointer, const std::string& message) {
    const TextPosition at = locator_ ? locator_->find(pointer) : TextPosition{};
    result_.diagnostics.push_back(
        {file_, at.line, at.column, Severity::error, (pointer.empty() ? "" : path_text(pointer) + ": ") + message});
  }

  void read_files(const json& files) {
    for (const auto& [fid, entry] : files.items()) {
      const std::string pointer = "/file/" + pointer_part(fid);
      if (!entry.is_object() || !entry.contains("fname") || !entry["fname"].is_string()) {
        error(pointer, "a file must be an object with its 'fname'");
        continue;
      }
      const std::string name = entry["fname"].get<std::string>();
      const std::string video = video_id_of_source(name);
      if (video.empty()) {
        error(pointer + "/fname", "the file '" + excerpt(name) +
                                      "' names no video id (its name, without the extension, may hold only letters, "
                                      "digits, '-' and '_'; it names the draft's file)");
        continue;
      }
      if (const auto taken = video_files_.find(video); taken != video_files_.end()) {
        error(pointer + "/fname", "the file '" + excerpt(name) + "' names the video '" + video + "', as the file '" +
                                      excerpt(taken->second) + "' does: each video is one draft");
        continue;
      }
      video_files_[video] = fid;
      videos_[fid] = video;
      std::string source = name;
      if (entry.contains("src") && entry["src"].is_string() && !entry["src"].get<std::string>().empty()) {
        source = entry["src"].get<std::string>();
      }
      if (!field_fault(source)) result_.video_sources[video] = source;
    }
  }

  /// The segment's text: its attribute that holds what it is about, an option's text for
  /// an attribute of options.
  std::optional<std::string> narration_of(const json& values) {
    std::vector<std::pair<std::string, std::string>> texts;  // attribute name, text
    for (const auto& [aid, value] : values.items()) {
      std::string text = value.is_string() ? value.get<std::string>() : value.is_number() ? value.dump() : "";
      std::string name;
      if (attributes_.contains(aid) && attributes_[aid].is_object()) {
        const json& attribute = attributes_[aid];
        if (attribute.contains("aname") && attribute["aname"].is_string())
          name = to_lower(attribute["aname"].get<std::string>());
        if (attribute.contains("options") && attribute["options"].is_object() && attribute["options"].contains(text) &&
            attribute["options"][text].is_string()) {
          text = attribute["options"][text].get<std::string>();
        }
      }
      if (!trim(text).empty()) texts.emplace_back(name, std::string(trim(text)));
    }
    if (texts.empty()) return std::nullopt;
    for (const auto& wanted : narration_names) {
      for (const auto& [name, text] : texts) {
        if (name == wanted) return text;
      }
    }
    return texts.front().second;
  }

  void read_segment(const std::string& key, const json& metadata, const json& views) {
    const std::string pointer = "/metadata/" + pointer_part(key);
    if (!metadata.is_object()) {
      error(pointer, "a metadata entry must be an object");
      return;
    }
    // Regions of frames (xy) are no segments of time: they are left out, and counted.
    if (metadata.contains("xy") && metadata["xy"].is_array() && !metadata["xy"].empty()) {
      ++result_.not_segments;
      return;
    }
    if (!metadata.contains("z") || !metadata["z"].is_array() || metadata["z"].size() != 2 ||
        !metadata["z"][0].is_number() || !metadata["z"][1].is_number()) {
      error(pointer + "/z", "a temporal segment's z must be [start, end], two numbers of seconds");
      return;
    }
    const double start = metadata["z"][0].get<double>(), end = metadata["z"][1].get<double>();
    if (!std::isfinite(start) || !std::isfinite(end) || start < 0 || end < 0 || start >= 1e9 || end >= 1e9) {
      error(pointer + "/z", "a segment's times must be seconds from 0 (not " + metadata["z"].dump() + ")");
      return;
    }
    if (end < start) {
      error(pointer + "/z",
            "this segment ends (" + seconds_text(end) + ") before it starts (" + seconds_text(start) + ")");
      return;
    }
    if (!metadata.contains("vid") || !metadata["vid"].is_string()) {
      error(pointer, "a segment must name its view ('vid')");
      return;
    }
    const std::string vid = metadata["vid"].get<std::string>();
    if (!views.contains(vid) || !views[vid].is_object() || !views[vid].contains("fid_list") ||
        !views[vid]["fid_list"].is_array() || views[vid]["fid_list"].empty()) {
      error(pointer + "/vid", "the segment's view '" + excerpt(vid) + "' is not in the project's 'view'");
      return;
    }
    const json& fid = views[vid]["fid_list"][0];
    const std::string fid_text = fid.is_string() ? fid.get<std::string>() : fid.dump();
    if (!videos_.count(fid_text)) {
      error(pointer + "/vid", "the segment's view '" + excerpt(vid) + "' shows the file '" + excerpt(fid_text) +
                                  "', which the project's 'file' does not list");
      return;
    }
    Segment segment;
    segment.video = videos_.at(fid_text);
    segment.start = seconds_text(start);
    segment.end = seconds_text(end);
    segment.start_s = start;
    segment.end_s = end;
    segment.line = locator_ ? locator_->find(pointer).line : 0;
    segment.order = result_.segments.size();
    const auto narration =
        metadata.contains("av") && metadata["av"].is_object() ? narration_of(metadata["av"]) : std::nullopt;
    if (!narration) {
      error(pointer + "/av", "the segment has no attribute text: nothing says what it is");
      return;
    }
    if (narration->size() > 65536) {
      error(pointer + "/av", "a text of more than 65536 bytes, which no segment holds");
      return;
    }
    if (const auto fault = field_fault(*narration)) {
      error(pointer + "/av", "the text '" + excerpt(*narration) + "' " + *fault);
      return;
    }
    segment.narration = *narration;
    result_.segments.push_back(std::move(segment));
  }

  std::string_view text_;
  std::string file_;
  std::optional<JsonLocator> locator_;
  SegmentsRead result_;
  json attributes_ = json::object();
  std::map<std::string, std::string> videos_;       // a file id's video id
  std::map<std::string, std::string> video_files_;  // a video id's file id
};

}  // namespace

SegmentsRead read_via_project(std::string_view text, const std::string& file) {
  return ViaReader(text, file).read();
}

}  // namespace foon::annotate
