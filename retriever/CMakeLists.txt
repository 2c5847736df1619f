# The retriever's option table, a library so that the tests use exactly what the tool runs.
add_library(foon_retrieve STATIC options.cc)
target_link_libraries(foon_retrieve PUBLIC foon foon_query foon_present PRIVATE foon_cli)

add_executable(foon-retrieve main.cc)
target_link_libraries(foon-retrieve PRIVATE foon_retrieve foon_present foon_cli nlohmann_json::nlohmann_json)
target_link_options(foon-retrieve PRIVATE ${FOON_TOOL_LINK_OPTIONS})
