// The FOON text writer: every dialect, from the compact arrays (nothing is expanded).

#include "foon/core/identity.h"
#include "foon/formats/label_check.h"
#include "foon/formats/pack/pack.h"
#include "foon/formats/writers.h"
#include "foon/util/parallel.h"
#include "foon/util/text_util.h"

namespace foon {

namespace {

/// What FOON text cannot hold even where the label rule allows it: a ',' in an ingredient
/// (it separates them in "{a,b}"), and a '*' ending a motion's label that is not the
/// composite marker. JSON and the pack hold both; the text writer refuses rather than
/// write a FOON that reads back as another.
void check_text_fields(const Foon& foon) {
  for (std::uint32_t n = 0; n < foon.node_count(); ++n) {
    for (const StateRecord& state : foon.states(foon.node(n))) {
      for (const LabelId ingredient : foon.ingredients(state)) {
        if (foon.text(ingredient).find(',') == std::string_view::npos) continue;
        throw WriteError("cannot write the ingredient \"" + std::string(foon.text(ingredient)) +
                         "\" in FOON text, where ',' separates ingredients (JSON or a pack can hold it)");
      }
    }
  }
  check_composite_markers(foon, "FOON text");
}

class TextWriter {
 public:
  TextWriter(const Foon& foon, Format format, const WriteOptions& options, const Sink& sink)
      : foon_(foon),
        sink_(sink),
        format_(format),
        end_of_line_(options.crlf ? "\r\n" : "\n"),
        vocabulary_(options.vocabulary ? options.vocabulary : &own_vocabulary_) {
    if (!options.vocabulary && format == Format::lab) assign_ids(foon, Format::lab, own_vocabulary_);
  }

  void write(std::size_t threads) {
    for (const auto& comment : foon_.header_comments) line(comment);
    if (foon_.leading_separator) line("//");
    if (threads > 1 && format_ != Format::lab && foon_.unit_count() > block) {
      flush();
      units_on_threads(threads);
    } else {
      units(0, foon_.unit_count());
    }
    for (const auto& comment : foon_.trailing_comments) line(comment);
    flush();
  }

 private:
  static constexpr std::size_t chunk = 1 << 20;
  /// Units a thread writes at a time: about 0.6 MB of text.
  static constexpr std::size_t block = 4096;

  void units(std::size_t begin, std::size_t end) {
    for (std::size_t unit = begin; unit < end; ++unit) {
      for (const LabelId comment : foon_.comments(unit)) line(text(comment));
      for (const auto node : foon_.input_nodes(unit)) object(foon_.node(node));
      motion(foon_.motion(unit));
      for (const auto node : foon_.output_nodes(unit)) object(foon_.node(node));
      line("//");
      if (out_.size() >= chunk) flush();
    }
  }

  /// The units in blocks, a few blocks a thread at a time, each written by a writer of its
  /// own into a string, the strings then put out in order. (Not for the lab dialect, whose
  /// writer gives labels their ids as it meets them.)
  void units_on_threads(std::size_t threads) {
    const std::size_t blocks = (foon_.unit_count() + block - 1) / block;
    const std::size_t round = threads * 4;
    std::vector<std::string> texts(round);
    for (std::size_t first = 0; first < blocks; first += round) {
      const std::size_t count = std::min(round, blocks - first);
      parallel_for(count, threads, [&](std::size_t i) {
        const std::size_t begin = (first + i) * block;
        std::string& text = texts[i];
        text.clear();
        const Sink into_text = [&text](std::string_view piece) { text += piece; };
        TextWriter part(foon_, format_, end_of_line_, into_text);
        part.units(begin, std::min(begin + block, foon_.unit_count()));
        part.flush();
      });
      for (std::size_t i = 0; i < count; ++i) sink_(texts[i]);
    }
  }

  /// A writer of some of the units, for units_on_threads (never of the lab dialect).
  TextWriter(const Foon& foon, Format format, const std::string& end_of_line, const Sink& sink)
      : foon_(foon), sink_(sink), format_(format), end_of_line_(end_of_line), vocabulary_(&own_vocabulary_) {}

  void flush() {
    sink_(out_);
    out_.clear();
  }
  std::string_view text(LabelId id) const { return foon_.text(id); }
  void line(std::string_view text) {
    out_ += text;
    out_ += end_of_line_;
  }
  void end_line() { out_ += end_of_line_; }

  /// The kind letter and, in the lab dialect, the id: the one written, else the
  /// vocabulary's for the label.
  void kind_and_id(char kind, VocabularyKind vocabulary, std::int64_t written, LabelId label) {
    out_ += kind;
    if (format_ != Format::lab) return;
    out_ += std::to_string(written != no_id ? written : written_id(*vocabulary_, vocabulary, std::string(text(label))));
  }

  void object(const NodeRecord& node) {
    if (format_ == Format::assignment) {
      assignment_object(node);
      return;
    }
    // What was not written (no flag in the assignment's files) is not invented, so that
    // every file writes back as it was read.
    kind_and_id('O', VocabularyKind::object, node.id, node.label);
    out_ += '\t';
    out_ += text(node.label);
    if (node.motion_flag >= 0 || node.marker != no_label) {
      out_ += '\t';
      out_ += std::to_string(node.motion_flag >= 0 ? node.motion_flag : 0);
    }
    if (node.marker != no_label) {
      out_ += '\t';
      out_ += text(node.marker);
    }
    end_line();
    for (const auto& state : foon_.states(node)) {
      kind_and_id('S', VocabularyKind::state, state.id, state.label);
      out_ += '\t';
      out_ += text(state.label);
      if (state.related != no_label) {
        out_ += "\t[";
        out_ += text(state.related);
        out_ += ']';
      }
      if (state.ingredient_count != none) {
        out_ += "\t{";
        ingredients(state);
        out_ += '}';
      }
      end_line();
    }
  }

  void ingredients(const StateRecord& state) {
    bool first = true;
    for (const LabelId ingredient : foon_.ingredients(state)) {
      if (!first) out_ += ',';
      first = false;
      out_ += text(ingredient);
    }
  }

  /// The course's layout of an object in its model (plain states, then the ingredients,
  /// then the container), with the text as written: the model's lower-casing is for
  /// comparing, not for writing, and the container's relation is the one annotated ("on
  /// [plate]" stays on: the course's files, which say "in" of every container, read back
  /// the same).
  void assignment_object(const NodeRecord& node) {
    out_ += "O\t";
    line(text(node.label));
    const StateRecord* with_ingredients = nullptr;
    const StateRecord* with_container = nullptr;
    for (const auto& state : foon_.states(node)) {
      if (state.ingredient_count != none) {
        with_ingredients = &state;
      } else if (state.related != no_label) {
        with_container = &state;
      } else {
        out_ += "S\t";
        line(text(state.label));
      }
    }
    if (with_ingredients) {
      out_ += "S\tcontains\t{";
      ingredients(*with_ingredients);
      line("}");
    }
    if (with_container) {  // the relation as annotated: "in [bowl]", "on [plate]"
      out_ += "S\t";
      out_ += text(with_container->label);
      out_ += "\t[";
      out_ += text(with_container->related);
      line("]");
    }
  }

  void motion(const MotionRecord& node) {
    if (format_ == Format::assignment) {
      out_ += "M\t";
      line(text(node.label));
      return;
    }
    kind_and_id('M', VocabularyKind::motion, node.id, node.label);
    out_ += '\t';
    out_ += text(node.label);
    if (node.composite) out_ += '*';
    for (std::size_t i = 0; i < node.time_count; ++i) {
      out_ += '\t';
      out_ += text(node.times[i]);
    }
    if (node.actor != no_label || node.success_rate != no_label) {
      if (node.time_count == 0) out_ += format_ == Format::lab ? "\tAssumed\tAssumed" : "\t<Assumed>";
      out_ += '\t';
      out_ += text(node.actor);
    }
    if (node.success_rate != no_label) {
      out_ += '\t';
      out_ += text(node.success_rate);
    }
    end_line();
  }

  const Foon& foon_;
  const Sink& sink_;
  Format format_;
  std::string end_of_line_;
  Vocabulary own_vocabulary_;
  const Vocabulary* vocabulary_;
  std::string out_;
};

}  // namespace

void write_text(const Foon& foon, Format format, const WriteOptions& options, const Sink& sink) {
  check_labels(foon);
  check_text_fields(foon);
  TextWriter(foon, format, options, sink).write(options.threads);
}

std::string write_text(const Foon& foon, Format format, const WriteOptions& options) {
  std::string out;
  write_text(foon, format, options, [&](std::string_view piece) { out += piece; });
  return out;
}

void write_foon(const Foon& foon, Format format, const WriteOptions& options, const Sink& sink) {
  switch (format) {
    case Format::json:
      return write_json(foon, options, sink);
    case Format::json_lab:
      return write_json_lab(foon, sink);
    case Format::dot:
      return sink(write_dot(foon));
    case Format::pack:
      return write_pack(foon, sink);
    case Format::clips:
      return write_clips(foon, sink, options.spreadsheet_safe);
    default:
      return write_text(foon, format, options, sink);
  }
}

std::string write_foon(const Foon& foon, Format format, const WriteOptions& options) {
  std::string out;
  write_foon(foon, format, options, [&](std::string_view piece) { out += piece; });
  return out;
}

}  // namespace foon
