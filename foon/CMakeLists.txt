add_library(foon STATIC
  util/atomic_file.cc
  util/diagnostics.cc
  formats/dot_writer.cc
  util/file_bytes.cc
  core/index.cc
  formats/formats.cc
  core/foon.cc
  formats/label_check.cc
  meaning/label_meaning.cc
  formats/label_rule.cc
  core/label_table.cc
  core/identity.cc
  formats/json_locator.cc
  formats/json_reader.cc
  formats/json_writer.cc
  formats/kitchen.cc
  core/model.cc
  formats/pack/pack_reader.cc
  formats/pack/pack_writer.cc
  util/progress.cc
  search/problem.cc
  search/hitting_set.cc
  search/minimal_tree.cc
  search/pddl.cc
  search/search.cc
  search/task_tree.cc
  formats/text_reader.cc
  util/text_util.cc
  formats/text_writer.cc
  formats/vocabulary.cc
  meaning/wordnet.cc
  formats/yaml_writer.cc
  formats/yaml_tree.cc
)
target_include_directories(foon PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>
  PRIVATE ${LIBYAML_INCLUDE_DIR} ${WORDNET_INCLUDE_DIR})
# The libraries behind libfoon.a: those of this build (static, for the tools), and in an
# installed libfoon the system's by name (-lyaml ...), found wherever the user's linker looks.
target_link_libraries(foon PUBLIC Boost::headers Threads::Threads
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
    $<BUILD_INTERFACE:${LIBYAML_LIBRARY}> $<BUILD_INTERFACE:${XXHASH_LIBRARY}> $<BUILD_INTERFACE:${WORDNET_LIBRARY}>
    $<INSTALL_INTERFACE:yaml> $<INSTALL_INTERFACE:xxhash> $<INSTALL_INTERFACE:wordnet>)
