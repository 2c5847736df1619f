// Every YAML writer's output read back as other programs read it: with libyaml (the
// tools' own reader) and with PyYAML (YAML 1.1's safe_load, and a loader of the YAML 1.2
// core schema; tests/unit/yaml_read_back.py), over the hostile labels of the importer's
// property test. Each label must come back as the same text: "0x1f", ".5", "=", "<<",
// "~" or "017" written bare would come back as a number, a null, or not at all.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "foon/annotation/annotation.h"
#include "foon/annotation/importer.h"
#include "foon/formats/writers.h"
#include "foon/formats/yaml_tree.h"
#include "foon/formats/yaml_writer.h"
#include "foon/merge/suggestions.h"
#include "hostile_labels.h"
#include "test_support.h"

namespace foon {
namespace {

using Json = nlohmann::json;
using testing::hostile_labels;

/// The document as read with libyaml, every scalar a text but the values of the typed keys
/// (flags and rates, written as a boolean and a number on purpose).
Json as_json(const YamlNode& node, const std::set<std::string>& typed_keys, bool typed = false) {
  if (node.is_map()) {
    Json map = Json::object();
    for (const auto& [key, value] : node.pairs) {
      map[key.scalar] = as_json(value, typed_keys, typed_keys.count(key.scalar) > 0);
    }
    return map;
  }
  if (node.is_sequence()) {
    Json list = Json::array();
    for (const auto& item : node.items) list.push_back(as_json(item, typed_keys));
    return list;
  }
  if (node.is_null()) return nullptr;
  return typed ? Json::parse(node.scalar) : Json(node.scalar);
}

Json read_with_libyaml(const std::string& yaml, const std::set<std::string>& typed_keys = {}) {
  const auto parsed = parse_yaml(yaml);
  if (const auto* error = std::get_if<YamlError>(&parsed)) {
    ADD_FAILURE() << "libyaml cannot read it: " << error->sentence() << "\n" << yaml;
    return nullptr;
  }
  return as_json(std::get<YamlNode>(parsed), typed_keys);
}

/// Writes each document and what it must read as into a folder, and has PyYAML read them.
void expect_python_reads_them_so(const std::vector<std::pair<std::string, std::pair<std::string, Json>>>& documents) {
  const auto folder = std::filesystem::temp_directory_path() / ("foon-yaml-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  for (const auto& [name, document] : documents) {
    std::ofstream(folder / (name + ".yaml"), std::ios::binary) << document.first;
    std::ofstream(folder / (name + ".json"), std::ios::binary) << document.second.dump(1);
  }
  const std::string command =
      "python3 " + std::string(FOON_TESTS_DIR) + "/unit/yaml_read_back.py '" + folder.string() + "' 2>&1";
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buffer[4096];
  while (const std::size_t got = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, got);
  const int status = ::pclose(pipe);
  std::filesystem::remove_all(folder);
  EXPECT_EQ(status, 0) << output;
}

TEST(YamlWriters, EveryTextReadsBackAsTheSameTextWithLibyamlAndPyYaml) {
  std::vector<std::pair<std::string, std::pair<std::string, Json>>> documents;

  // The emitter, each label in a block list, a flow list, and as keys and values of maps.
  YamlWriter writer;
  Json expected = Json::object();
  writer.begin_map();
  for (const bool flow : {false, true}) {
    writer.text(flow ? "flow list" : "list");
    writer.begin_list(flow);
    for (const auto& label : hostile_labels) writer.text(label);
    writer.end_list();
    writer.text(flow ? "flow map" : "map");
    writer.begin_map(flow);
    for (const auto& label : hostile_labels) {
      writer.text(label);
      writer.text(label);
    }
    writer.end_map();
    expected[flow ? "flow list" : "list"] = hostile_labels;
    Json map = Json::object();
    for (const auto& label : hostile_labels) map[label] = label;
    expected[flow ? "flow map" : "map"] = map;
  }
  writer.end_map();
  const std::string emitted = writer.finish();
  EXPECT_EQ(read_with_libyaml(emitted), expected) << emitted;
  documents.push_back({"emitter", {emitted, expected}});

  // yaml_scalar, in a file laid out by hand as the suggestions are.
  std::string laid_out = "list:\n";
  for (const auto& label : hostile_labels) laid_out += "  - " + yaml_scalar(label) + "\n";
  laid_out += "map:\n";
  for (const auto& label : hostile_labels) laid_out += "  " + yaml_scalar(label) + ": " + yaml_scalar(label) + "\n";
  const Json by_hand = {{"list", expected["list"]}, {"map", expected["map"]}};
  EXPECT_EQ(read_with_libyaml(laid_out), by_hand) << laid_out;
  documents.push_back({"yaml_scalar", {laid_out, by_hand}});

  // --import: a unit per label, the label as its motion, object, state, related object and
  // ingredient, and the title and the notes.
  annotate::Annotation annotation;
  annotation.video_id = "hostile";
  annotation.title = "0x1f";
  annotation.notes = {"=", "0x1f", ".5"};
  for (const auto& label : hostile_labels) {
    // FOON text keeps no ',', '[', ']', '{' or '}' in related objects and ingredients.
    const std::string related =
        label.find_first_of(",[]{}") == std::string::npos ? std::string(trim(label)) : std::string("bowl");
    annotate::AnnotatedUnit unit;
    unit.motion = std::string(trim(label));
    unit.actor = "robot";
    unit.success_rate = "0.5";
    annotate::AnnotatedObject input, output;
    input.node.motion_flag = 0;
    input.node.label = label;
    State plain;
    plain.label = label;
    input.node.states.push_back(plain);
    State in;
    in.label = "in";
    in.related_object = related;
    input.node.states.push_back(in);
    output.node.label = label;
    State contains;
    contains.label = "contains";
    contains.ingredients = std::vector<std::string>{related};
    output.node.states.push_back(contains);
    output.node.motion_flag = 1;
    unit.inputs.push_back(input);
    unit.outputs.push_back(output);
    annotation.units.push_back(unit);
  }
  const Foon subgraph = annotate::to_subgraph(annotation);
  std::vector<Diagnostic> diagnostics;
  const std::string imported = annotate::to_annotation_yaml(subgraph, "hostile", "hostile.txt", diagnostics);
  EXPECT_TRUE(diagnostics.empty()) << testing::messages(diagnostics)[0];
  const auto again = annotate::read_annotation(imported, "hostile.yaml");
  ASSERT_TRUE(again.annotation) << testing::messages(again.diagnostics)[0] << "\n" << imported;
  EXPECT_EQ(write_foon(annotate::to_subgraph(*again.annotation), Format::idless), write_foon(subgraph, Format::idless));
  const Json as_imported = read_with_libyaml(imported, {"in_motion", "goal", "success_rate"});
  EXPECT_EQ(as_imported["units"][0]["inputs"][0]["object"], hostile_labels[0]);
  documents.push_back({"import", {imported, as_imported}});

  // --suggest-labels: each label mapped to the next, objects, states and motions alike.
  std::vector<merge::LabelCensus::Pair> pairs;
  Json suggested = {{"objects", Json::object()}, {"states", Json::object()}, {"motions", Json::object()}};
  const std::pair<merge::LabelKind, const char*> kinds[] = {{merge::LabelKind::object, "objects"},
                                                            {merge::LabelKind::state, "states"},
                                                            {merge::LabelKind::motion, "motions"}};
  for (std::size_t i = 0; i + 1 < hostile_labels.size(); i += 2) {
    const auto& [kind, map] = kinds[(i / 2) % 3];
    pairs.push_back({kind, hostile_labels[i], hostile_labels[i + 1], 1, 2, "a.txt", "b.txt", 3, 4,
                     merge::SameBecause::spacing, "the evidence"});
    suggested[map][hostile_labels[i]] = hostile_labels[i + 1];
  }
  const std::string suggestions = merge::suggestion_file(pairs, 2, false);
  EXPECT_EQ(read_with_libyaml(suggestions), suggested) << suggestions;
  documents.push_back({"suggestions", {suggestions, suggested}});

  expect_python_reads_them_so(documents);
}

}  // namespace
}  // namespace foon
