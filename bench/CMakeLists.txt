# The synthetic FOON generator (the scale report and the nothing-lost tests use it), a
# reader that only reads, for the report, and the lab's run in both object models.
add_executable(foon-synthetic generate_synthetic.cc synthetic_foon.cc)
target_link_libraries(foon-synthetic PRIVATE foon nlohmann_json::nlohmann_json)
target_link_options(foon-synthetic PRIVATE ${FOON_TOOL_LINK_OPTIONS})
add_executable(foon-read read_corpus.cc)
target_link_libraries(foon-read PRIVATE foon)
target_link_options(foon-read PRIVATE ${FOON_TOOL_LINK_OPTIONS})
# What the course's object model skips on the lab's videos (docs/retrieval.md).
add_executable(foon-lab-model-run lab_model_run.cc)
target_link_libraries(foon-lab-model-run PRIVATE foon nlohmann_json::nlohmann_json)

if(FOON_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(foon_bench foon_bench.cc synthetic_foon.cc lab_run.cc lab_run_bench.cc)
  target_link_libraries(foon_bench PRIVATE foon foon_merge foon_retrieve benchmark::benchmark)
  target_compile_definitions(foon_bench PRIVATE FOON_DATA_DIR="${FOON_DATA_DIR}")
  # foon-annotate --segments on EPIC-KITCHENS: a program of its own, which counts the heap.
  add_executable(foon_segments_bench segments_bench.cc)
  target_link_libraries(foon_segments_bench PRIVATE foon benchmark::benchmark)
  target_compile_definitions(foon_segments_bench PRIVATE FOON_DATA_DIR="${FOON_DATA_DIR}"
    FOON_SEGMENT_MAPS="${PROJECT_SOURCE_DIR}/segments")
endif()
