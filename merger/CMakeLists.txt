# The merger's own code is a library so that the tests use exactly what the tool runs.
add_library(foon_merge STATIC
  id_check.cc
  labels.cc
  label_judgement.cc
  likely_duplicates.cc
  merge.cc
  suggestions.cc
  vocabulary_schema.cc
)
target_link_libraries(foon_merge PUBLIC foon)

add_executable(foon-merge main.cc)
target_link_libraries(foon-merge PRIVATE foon_merge foon_cli nlohmann_json::nlohmann_json)
target_link_options(foon-merge PRIVATE ${FOON_TOOL_LINK_OPTIONS})
