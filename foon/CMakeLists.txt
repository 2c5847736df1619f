# The FOON library, in layers, each a static library that declares what it needs; a layer
# uses only the ones below it:
#
#   search    task-tree retrieval (foon/search/)
#   meaning   what labels mean: WordNet (foon/meaning/), the one layer that links it
#   formats   reading and writing every format, the pack file in pack/ (foon/formats/)
#   core      the compact FOON: labels, records, the store, its index and its network
#   util      diagnostics, whole-file bytes, atomic outputs, progress, text helpers
#
# `foon` (foon::foon when installed) is all of them. Headers under a detail/ folder are not
# part of the interface and are not installed. The libraries behind a layer are this
# build's (static, for the tools) while building and, once installed, the system's by name
# (-lyaml ...), found wherever the user's linker looks.

add_library(foon_util STATIC
  util/atomic_file.cc
  util/cores.cc
  util/diagnostics.cc
  util/file_bytes.cc
  util/installed_files.cc
  util/progress.cc
  util/text_util.cc
  util/unicode.cc
)
target_include_directories(foon_util PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_include_directories(foon_util PRIVATE ${ICU_INCLUDE_DIR})
target_link_libraries(foon_util PUBLIC Threads::Threads
  PRIVATE $<BUILD_INTERFACE:${ICU_UC_LIBRARY}> $<INSTALL_INTERFACE:icuuc>)

add_library(foon_core STATIC
  core/demonstration.cc
  core/foon.cc
  core/foon_arrays.cc
  core/identity.cc
  core/index.cc
  core/label_table.cc
  core/model.cc
  core/times.cc
)
target_include_directories(foon_core PRIVATE ${XXHASH_INCLUDE_DIR})
target_link_libraries(foon_core PUBLIC foon_util Boost::headers
  PRIVATE $<BUILD_INTERFACE:${XXHASH_LIBRARY}> $<INSTALL_INTERFACE:xxhash>)

add_library(foon_formats STATIC
  formats/clips_writer.cc
  formats/dot_writer.cc
  formats/formats.cc
  formats/json_locator.cc
  formats/json_document_reader.cc
  formats/json_reader.cc
  formats/json_writer.cc
  formats/kitchen.cc
  formats/kitchen_match.cc
  formats/label_check.cc
  formats/label_rule.cc
  formats/label_rules.cc
  formats/plain_object_list.cc
  formats/text_line_readers.cc
  formats/text_reader.cc
  formats/text_writer.cc
  formats/vocabulary.cc
  formats/write_ids.cc
  formats/yaml_tree.cc
  formats/yaml_writer.cc
  formats/pack/pack_checks.cc
  formats/pack/pack_reader.cc
  formats/pack/pack_writer.cc
)
target_include_directories(foon_formats PRIVATE ${LIBYAML_INCLUDE_DIR} ${XXHASH_INCLUDE_DIR})
target_link_libraries(foon_formats PUBLIC foon_core
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
    $<BUILD_INTERFACE:${LIBYAML_LIBRARY}> $<BUILD_INTERFACE:${XXHASH_LIBRARY}>
    $<INSTALL_INTERFACE:yaml> $<INSTALL_INTERFACE:xxhash>)

add_library(foon_meaning STATIC
  meaning/label_meaning.cc
  meaning/wordnet.cc
)
target_include_directories(foon_meaning PRIVATE ${WORDNET_INCLUDE_DIR})
target_link_libraries(foon_meaning PUBLIC foon_core
  PRIVATE $<BUILD_INTERFACE:${WORDNET_LIBRARY}> $<INSTALL_INTERFACE:wordnet>)

add_library(foon_search STATIC
  search/hitting_set.cc
  search/minimal_tree.cc
  search/pddl.cc
  search/problem.cc
  search/search.cc
  search/support_programme.cc
  search/task_tree.cc
)
# CBC, for the integer programmes of optimal (support_programme.h): the build's libraries
# while building, the system's by name once installed.
target_include_directories(foon_search PRIVATE ${CBC_INCLUDE_DIR})
set(coin_link "")
foreach(library ${COIN_LIBRARIES})
  list(APPEND coin_link "$<BUILD_INTERFACE:${${library}_LIBRARY}>")
endforeach()
foreach(dependency ${COIN_ARCHIVE_DEPENDENCIES})
  list(APPEND coin_link "$<BUILD_INTERFACE:${dependency}>")
endforeach()
foreach(library Cbc Cgl OsiClp Clp Osi CoinUtils)
  list(APPEND coin_link "$<INSTALL_INTERFACE:${library}>")
endforeach()
target_link_libraries(foon_search PUBLIC foon_formats PRIVATE ${coin_link})

# The annotation format: YAML annotations of videos read and checked, skeletons, FOON files
# imported into YAML, an annotation's subgraph; drafts made from segments (segments/).
add_library(foon_annotation STATIC
  annotation/annotation_reader.cc
  annotation/draft_list.cc
  annotation/draft_marks.cc
  annotation/importer.cc
  annotation/known_labels.cc
  annotation/sequence_checks.cc
  annotation/skeleton.cc
  annotation/subgraph.cc
  annotation/yaml_values.cc
  annotation/segments/csv_records.cc
  annotation/segments/draft_run.cc
  annotation/segments/draft_unit.cc
  annotation/segments/draft_writer.cc
  annotation/segments/elan_text.cc
  annotation/segments/epic_csv.cc
  annotation/segments/narration.cc
  annotation/segments/segment.cc
  annotation/segments/segment_maps.cc
  annotation/segments/via_json.cc
)
target_link_libraries(foon_annotation PUBLIC foon_formats PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# The merge: the union of subgraphs, duplicates removed, labels normalised and reconciled,
# likely duplicates judged (by WordNet, hence meaning), ids checked, labels suggested, the
# vocabulary schema editors complete from.
add_library(foon_merge STATIC
  merge/id_check.cc
  merge/labels.cc
  merge/label_judgement.cc
  merge/likely_duplicates.cc
  merge/merge.cc
  merge/merge_outputs.cc
  merge/suggestions.cc
  merge/vocabulary_schema.cc
)
target_link_libraries(foon_merge PUBLIC foon_meaning foon_formats PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# The query: a goal resolved as the tools' --goal does, substitutes for what the kitchen
# lacks, steps handed to a person, the answer and the texts of its verdict.
add_library(foon_query STATIC
  query/answer.cc
  query/goals.cc
  query/output_names.cc
  query/report.cc
  query/retrieval_inputs.cc
  query/search_request.cc
  query/summary_tables.cc
  query/substitutes.cc
)
target_link_libraries(foon_query PUBLIC foon_search foon_meaning foon_formats PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# What the tools show people: a video's review page and a task tree's page, escaping and
# safe links for them, Graphviz run as a program (no shell) to draw them, and the server of
# live review pages (foon-annotate --serve: Boost.Beast, header-only like the rest of
# Boost used here, so the static tools link it).
add_library(foon_present STATIC
  present/annotation_outputs.cc
  present/graphviz.cc
  present/html.cc
  present/review_folder.cc
  present/review_page.cc
  present/review_page_assets.cc
  present/review_server.cc
  present/review_site.cc
  present/review_yaml.cc
  present/tree_outputs.cc
  present/tree_page.cc
)
target_link_libraries(foon_present PUBLIC foon_annotation foon_query PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

add_library(foon INTERFACE)
target_link_libraries(foon INTERFACE foon_search foon_meaning foon_annotation foon_merge foon_query foon_present)

set(FOON_LIBRARIES foon_util foon_core foon_formats foon_meaning foon_search foon_annotation foon_merge foon_query foon_present foon PARENT_SCOPE)
