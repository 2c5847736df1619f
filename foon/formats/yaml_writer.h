#pragma once
/// YAML written by libyaml's emitter, the library that reads it back: a document is given
/// as events (maps, lists, scalars) and libyaml lays it out and quotes every scalar that
/// needs it (a ':', a '#', a leading blank, a tab, a line break, a control character).
/// One rule is added: a text that a YAML 1.1 reader (the editors' schema validation, the
/// lab's Python) or a YAML 1.2 core-schema reader would take for anything but a text is
/// double-quoted, so that it stays text everywhere: booleans and nulls of both schemas
/// ("on", "no", "~"), integers in every base ("42", "0x1f", "0o17", "017", "1_000"), floats
/// (".5", "1e3", ".inf"), sexagesimal numbers and times ("0:12"), dates, "<<" and "=".

#include <memory>
#include <string>
#include <string_view>

namespace foon {

class YamlWriter {
 public:
  YamlWriter();
  ~YamlWriter();
  YamlWriter(const YamlWriter&) = delete;
  YamlWriter& operator=(const YamlWriter&) = delete;

  /// FLOW: on one line, "{a: b}" or "[a, b]"; else one entry a line.
  void begin_map(bool flow = false);
  void end_map();
  void begin_list(bool flow = false);
  void end_list();
  /// A text, as text.
  void text(std::string_view value);
  /// A number or a boolean, written as it is, unquoted.
  void plain(std::string_view value);
  /// The document. Throws std::runtime_error if libyaml refused an event (a bug here).
  std::string finish();

 private:
  struct Emitter;
  std::unique_ptr<Emitter> emitter_;
};

/// One text as a YAML scalar, as the emitter writes it: for files laid out by hand around
/// comments (the merger's suggested reconciliation file).
std::string yaml_scalar(std::string_view text);

/// A text for a YAML comment: every character a FOON may not hold (a line break among
/// them) becomes '?', so that the comment stays one comment.
std::string yaml_comment_text(const std::string& text);

}  // namespace foon
