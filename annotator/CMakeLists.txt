# The annotator's own code is a library so that the tests use exactly what the tool runs.
add_library(foon_annotate STATIC annotation_reader.cc importer.cc sequence_checks.cc subgraph.cc yaml_tree.cc)
target_include_directories(foon_annotate PRIVATE ${LIBYAML_INCLUDE_DIR})
target_link_libraries(foon_annotate PUBLIC foon PRIVATE ${LIBYAML_LIBRARY})

add_executable(foon-annotate main.cc)
target_link_libraries(foon-annotate PRIVATE foon_annotate)
