# The review page, a library so that the tests use exactly what the tool runs.
add_library(foon_annotate STATIC review_page.cc)
target_link_libraries(foon_annotate PUBLIC foon foon_annotation PRIVATE foon_present nlohmann_json::nlohmann_json)

add_executable(foon-annotate main.cc)
target_link_libraries(foon-annotate PRIVATE foon_annotate foon_cli)
target_link_options(foon-annotate PRIVATE ${FOON_TOOL_LINK_OPTIONS})
