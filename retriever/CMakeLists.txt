# The retriever's own code is a library so that the tests use exactly what the tool runs.
add_library(foon_retrieve STATIC answer.cc goals.cc options.cc report.cc substitutes.cc tree_page.cc)
target_link_libraries(foon_retrieve PUBLIC foon PRIVATE foon_cli foon_present nlohmann_json::nlohmann_json)

add_executable(foon-retrieve main.cc)
target_link_libraries(foon-retrieve PRIVATE foon_retrieve foon_cli nlohmann_json::nlohmann_json)
target_link_options(foon-retrieve PRIVATE ${FOON_TOOL_LINK_OPTIONS})
