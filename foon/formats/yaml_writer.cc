#include "foon/formats/yaml_writer.h"

#include <yaml.h>

#include <regex>
#include <set>
#include <stdexcept>

#include "foon/formats/label_rule.h"
#include "foon/util/text_util.h"

namespace foon {

namespace {

/// Whether a YAML 1.1 reader (PyYAML's resolvers, which follow its type repository) or a
/// YAML 1.2 core-schema reader resolves the plain scalar as something other than text.
bool reads_as_other_than_text(std::string_view text) {
  // Booleans and nulls of both schemas, in any case ("y" and "n" are YAML 1.1's too), the
  // merge key "<<" and the value key "=" (on which PyYAML's safe_load fails).
  static const std::set<std::string> words = {"y",    "n", "yes",  "no",   "on",    "off",   "true", "false",
                                              "null", "~", ".nan", ".inf", "-.inf", "+.inf", "<<",   "="};
  if (text.empty() || words.count(to_lower(text))) return true;  // an empty plain scalar is a null
  // Numbers in every base and form, and sexagesimal times ("0:12", "1:02:03"), broadly.
  if (text.find_first_not_of("0123456789.+-eE_:xXoObB") == std::string_view::npos &&
      text.find_first_of("0123456789") != std::string_view::npos) {
    return true;
  }
  // What holds other letters: hexadecimal integers (0x1f) and YAML 1.1 timestamps, both of
  // which start with a digit or a sign.
  if (!((text[0] >= '0' && text[0] <= '9') || text[0] == '+' || text[0] == '-')) return false;
  static const std::regex other(
      "[-+]?0x[0-9a-fA-F_]+|"
      "[0-9]{4}-[0-9]{1,2}-[0-9]{1,2}(([Tt]|[ \\t]+)[0-9]{1,2}:[0-9]{2}:[0-9]{2}(\\.[0-9]*)?"
      "([ \\t]*(Z|[-+][0-9]{1,2}(:[0-9]{2})?))?)?");
  return std::regex_match(text.begin(), text.end(), other);
}

int append_output(void* data, unsigned char* buffer, std::size_t size) {
  static_cast<std::string*>(data)->append(reinterpret_cast<const char*>(buffer), size);
  return 1;
}

}  // namespace

struct YamlWriter::Emitter {
  yaml_emitter_t emitter;
  std::string output;

  Emitter() {
    yaml_emitter_initialize(&emitter);
    yaml_emitter_set_output(&emitter, append_output, &output);
    yaml_emitter_set_unicode(&emitter, 1);  // UTF-8 as it is, not \u escapes
    yaml_emitter_set_width(&emitter, -1);   // no folding of long lines
    yaml_emitter_set_indent(&emitter, 2);
  }
  ~Emitter() { yaml_emitter_delete(&emitter); }

  void emit(yaml_event_t& event, int initialized) {
    if (!initialized || !yaml_emitter_emit(&emitter, &event)) {
      throw std::runtime_error(std::string("the YAML emitter refused an event: ") +
                               (emitter.problem ? emitter.problem : "out of memory"));
    }
  }
};

YamlWriter::YamlWriter() : emitter_(std::make_unique<Emitter>()) {
  yaml_event_t event;
  emitter_->emit(event, yaml_stream_start_event_initialize(&event, YAML_UTF8_ENCODING));
  emitter_->emit(event, yaml_document_start_event_initialize(&event, nullptr, nullptr, nullptr, 1));
}

YamlWriter::~YamlWriter() = default;

void YamlWriter::begin_map(bool flow) {
  yaml_event_t event;
  emitter_->emit(event, yaml_mapping_start_event_initialize(&event, nullptr, nullptr, 1,
                                                            flow ? YAML_FLOW_MAPPING_STYLE : YAML_BLOCK_MAPPING_STYLE));
}

void YamlWriter::end_map() {
  yaml_event_t event;
  emitter_->emit(event, yaml_mapping_end_event_initialize(&event));
}

void YamlWriter::begin_list(bool flow) {
  yaml_event_t event;
  emitter_->emit(event, yaml_sequence_start_event_initialize(
                            &event, nullptr, nullptr, 1, flow ? YAML_FLOW_SEQUENCE_STYLE : YAML_BLOCK_SEQUENCE_STYLE));
}

void YamlWriter::end_list() {
  yaml_event_t event;
  emitter_->emit(event, yaml_sequence_end_event_initialize(&event));
}

void YamlWriter::text(std::string_view value) {
  yaml_event_t event;
  const auto style = reads_as_other_than_text(value) ? YAML_DOUBLE_QUOTED_SCALAR_STYLE : YAML_ANY_SCALAR_STYLE;
  auto* bytes = reinterpret_cast<yaml_char_t*>(const_cast<char*>(value.data()));
  emitter_->emit(event, yaml_scalar_event_initialize(&event, nullptr, nullptr, bytes, static_cast<int>(value.size()), 1,
                                                     1, style));
}

void YamlWriter::plain(std::string_view value) {
  yaml_event_t event;
  auto* bytes = reinterpret_cast<yaml_char_t*>(const_cast<char*>(value.data()));
  emitter_->emit(event, yaml_scalar_event_initialize(&event, nullptr, nullptr, bytes, static_cast<int>(value.size()), 1,
                                                     1, YAML_PLAIN_SCALAR_STYLE));
}

std::string YamlWriter::finish() {
  yaml_event_t event;
  emitter_->emit(event, yaml_document_end_event_initialize(&event, 1));
  emitter_->emit(event, yaml_stream_end_event_initialize(&event));
  if (!yaml_emitter_flush(&emitter_->emitter)) throw std::runtime_error("the YAML emitter could not flush");
  return std::move(emitter_->output);
}

std::string yaml_scalar(std::string_view text) {
  // As the value of a one-entry block map, "k: scalar\n": quoted as a value is in a file.
  YamlWriter writer;
  writer.begin_map();
  writer.text("k");
  writer.text(text);
  writer.end_map();
  std::string document = writer.finish();
  document.erase(0, document.find(": ") + 2);
  while (!document.empty() && document.back() == '\n') document.pop_back();
  return document;
}

std::string yaml_comment_text(const std::string& text) {
  std::string out;
  std::string_view rest = text;
  while (const auto fault = find_char_fault(rest, /*tabs_allowed=*/false)) {
    out.append(rest.substr(0, fault->offset));
    out += '?';
    // Skip the whole character: its lead byte tells how long it is.
    const auto lead = static_cast<unsigned char>(rest[fault->offset]);
    std::size_t length = 1;
    if (fault->valid_utf8) length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 1;
    rest.remove_prefix(std::min(rest.size(), fault->offset + length));
  }
  out.append(rest);
  return out;
}

}  // namespace foon
