add_executable(foon-merge main.cc)
target_link_libraries(foon-merge PRIVATE foon_merge foon_cli nlohmann_json::nlohmann_json)
target_link_options(foon-merge PRIVATE ${FOON_TOOL_LINK_OPTIONS})
