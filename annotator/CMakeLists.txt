add_executable(foon-annotate main.cc)
target_link_libraries(foon-annotate PRIVATE foon_annotation foon_present foon_cli)
target_link_options(foon-annotate PRIVATE ${FOON_TOOL_LINK_OPTIONS})
