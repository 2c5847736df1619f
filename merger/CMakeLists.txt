# The merger's option table, a library so that the tests may use exactly what the tool runs.
add_library(foon_merge_options STATIC options.cc)
target_link_libraries(foon_merge_options PUBLIC foon_formats PRIVATE foon_cli)

add_executable(foon-merge main.cc)
target_link_libraries(foon-merge PRIVATE foon_merge_options foon_merge foon_cli)
target_link_options(foon-merge PRIVATE ${FOON_TOOL_LINK_OPTIONS})
