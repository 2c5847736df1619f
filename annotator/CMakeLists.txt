add_executable(foon-annotate main.cc options.cc)
target_link_libraries(foon-annotate PRIVATE foon_annotation foon_present foon_cli)
target_link_options(foon-annotate PRIVATE ${FOON_TOOL_LINK_OPTIONS})
# The verbs and nouns maps of --segments, when the tool is not installed (then they are in
# PREFIX/share/foon/segments).
target_compile_definitions(foon-annotate PRIVATE FOON_SEGMENT_MAPS="${PROJECT_SOURCE_DIR}/segments")
