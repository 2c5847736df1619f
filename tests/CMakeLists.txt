include(GoogleTest)

add_executable(foon_unit_tests
  unit/annotation_round_trip_test.cc
  unit/annotation_test.cc
  unit/answer_test.cc
  unit/assist_test.cc
  unit/atomic_file_test.cc
  unit/command_line_test.cc
  unit/enum_names_test.cc
  unit/file_bytes_test.cc
  unit/forged_pack_test.cc
  unit/graph_test.cc
  unit/pack_test.cc
  unit/pddl_test.cc
  unit/plain_object_list_test.cc
  unit/progress_test.cc
  unit/review_page_test.cc
  unit/identity_test.cc
  unit/json_test.cc
  unit/kitchen_match_test.cc
  unit/kitchen_relations_test.cc
  unit/known_labels_test.cc
  unit/label_round_trip_test.cc
  unit/label_rule_test.cc
  unit/label_judgement_test.cc
  unit/merge_test.cc
  unit/substitutes_test.cc
  unit/suggestions_test.cc
  unit/minimal_tree_test.cc
  unit/retrieve_options_test.cc
  unit/robustness_test.cc
  unit/search_request_test.cc
  unit/search_test.cc
  unit/segment_drafts_test.cc
  unit/segments_robustness_test.cc
  unit/segments_test.cc
  unit/text_reader_test.cc
  unit/unicode_test.cc
  unit/vocabulary_test.cc
  unit/weighted_round_trip_test.cc
  unit/writer_test.cc
  unit/yaml_writers_test.cc
)
target_link_libraries(foon_unit_tests PRIVATE foon foon_test_support foon_cli foon_merge foon_retrieve GTest::gtest_main)
target_compile_definitions(foon_unit_tests PRIVATE FOON_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/fuzz/regressions"
  FOON_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}" FOON_SEGMENT_MAPS="${PROJECT_SOURCE_DIR}/segments")
gtest_discover_tests(foon_unit_tests)

# Dataset tests read the public FOON data beside the checkout. Without it they skip, unless
# FOON_REQUIRE_DATASET=1 is set (as CI does), when they fail.
add_executable(foon_dataset_tests
  dataset/annotate_dataset_test.cc
  dataset/assist_dataset_test.cc
  dataset/concurrency_dataset_test.cc
  dataset/dataset_support.cc
  dataset/label_suggestions_dataset_test.cc
  dataset/lab_formats_dataset_test.cc
  dataset/lab_run_dataset_test.cc
  # The lab run, which the benchmarks time too.
  ${PROJECT_SOURCE_DIR}/bench/lab_run.cc
  dataset/merge_dataset_test.cc
  dataset/pddl_dataset_test.cc
  dataset/read_dataset_test.cc
  dataset/retrieve_dataset_test.cc
  dataset/segments_dataset_test.cc
  dataset/substitutes_dataset_test.cc
)
target_link_libraries(foon_dataset_tests PRIVATE foon foon_test_support foon_merge foon_retrieve GTest::gtest_main)
target_include_directories(foon_dataset_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_compile_definitions(foon_dataset_tests PRIVATE
  FOON_DATA_DIR="${FOON_DATA_DIR}"
  FOON_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FOON_SEGMENT_MAPS="${PROJECT_SOURCE_DIR}/segments"
  # The figure of docs/annotating.md, "Starting from existing segments": the lab's units
  # with times that the drafts of its six EPIC-KITCHENS-55 videos find, which must not fall.
  FIDELITY_FLOOR=80U)
gtest_discover_tests(foon_dataset_tests)

# Golden tests of the command line: each folder under golden/<tool>/ is one case.
foreach(tool annotate merge retrieve)
  file(GLOB golden_cases LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/golden/${tool}/*")
  foreach(case ${golden_cases})
    if(IS_DIRECTORY ${case})
      get_filename_component(name ${case} NAME)
      add_test(NAME golden.${tool}.${name}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_case.sh ${case} $<TARGET_FILE:foon-${tool}>)
    endif()
  endforeach()
endforeach()

# The JSON that foon-retrieve writes matches its published schema.
add_test(NAME schema.task_tree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/schema/task_tree_outputs.sh $<TARGET_FILE:foon-retrieve>)

# foon-annotate and schemas/annotation.schema.json agree on every YAML annotation in the repo.
file(GLOB annotation_files
  "${PROJECT_SOURCE_DIR}/videos_annotations/*.yaml"
  "${CMAKE_CURRENT_SOURCE_DIR}/golden/annotate/*/video.yaml"
  "${CMAKE_CURRENT_SOURCE_DIR}/bad_input/annotation/*.yaml")
list(FILTER annotation_files EXCLUDE REGEX "/labels\\.yaml$")  # the reconciliation file, not a video
# Its aliases nest a billion deep: a schema validator walks every one (the tool does not).
list(FILTER annotation_files EXCLUDE REGEX "/billion-laughs\\.yaml$")
add_test(NAME schema.annotation
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/annotation_agreement.py $<TARGET_FILE:foon-annotate>
          ${PROJECT_SOURCE_DIR}/schemas/annotation.schema.json ${annotation_files})

# The vocabulary schema foon-merge writes lists the FOON's labels, and every shipped
# annotation validates with it: made from the golden cases' FOONs, and from the lab's 111
# revised subgraphs.
file(GLOB vocabulary_foons "${CMAKE_CURRENT_SOURCE_DIR}/golden/merge/dedup-two-videos/*.txt"
  "${CMAKE_CURRENT_SOURCE_DIR}/golden/merge/suggest-labels/*.txt"  # a hostile label among them
  "${CMAKE_CURRENT_SOURCE_DIR}/golden/retrieve/substitute/foon.txt" "${CMAKE_CURRENT_SOURCE_DIR}/golden/retrieve/tea-json/foon.txt")
set(shipped_annotations ${annotation_files})
list(FILTER shipped_annotations INCLUDE REGEX "/videos_annotations/")
add_test(NAME schema.vocabulary
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/vocabulary_schema.py $<TARGET_FILE:foon-merge>
          ${PROJECT_SOURCE_DIR}/schemas/annotation.schema.json ${vocabulary_foons} -- ${shipped_annotations})
set_tests_properties(schema.vocabulary PROPERTIES ENVIRONMENT FOON_ANNOTATE=$<TARGET_FILE:foon-annotate>)
file(GLOB lab_subgraphs "${FOON_DATA_DIR}/foon-lab/task-tree-generation/subgraphs/TXT/*.txt")
if(lab_subgraphs)
  add_test(NAME schema.vocabulary_of_the_lab_data
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/vocabulary_schema.py $<TARGET_FILE:foon-merge>
            ${PROJECT_SOURCE_DIR}/schemas/annotation.schema.json ${lab_subgraphs} -- ${shipped_annotations})
endif()

# The review pages of the shipped videos and of hostile and warned-about annotations, opened
# in headless Chromium: nodes, links at their times, problems on their nodes, escaping.
file(GLOB review_fixtures "${CMAKE_CURRENT_SOURCE_DIR}/review/*.yaml")
add_test(NAME review.pages_in_a_browser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/review/review_pages.py $<TARGET_FILE:foon-annotate>
          ${review_fixtures} ${shipped_annotations})

add_test(NAME review.tree_pages_in_a_browser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/review/tree_pages.py $<TARGET_FILE:foon-retrieve>
          ${CMAKE_CURRENT_SOURCE_DIR}/review/hostile-tree ${CMAKE_CURRENT_SOURCE_DIR}/golden/retrieve/tea-json)
# foon-annotate --serve over plain HTTP: what its one thread must never wait for (a dot under
# way when it is stopped, a FIFO in an annotation's place).
add_test(NAME review.serve_over_http
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/review/serve_over_http.py $<TARGET_FILE:foon-annotate>)
# The review page beside its video (a click seeks, the current unit marked with its YAML
# lines), and foon-annotate --serve's live pages, in Chromium driven by puppeteer-core
# (pinned in tests/review/package-lock.json, installed by npm into the build folder once;
# skipped only when npm's registry cannot be reached); each makes its video with ffmpeg.
foreach(browser_test player serve)
  add_test(NAME review.${browser_test}_in_chromium
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/review/${browser_test}_in_chromium.py
            $<TARGET_FILE:foon-annotate> ${PROJECT_BINARY_DIR}/review-browser)
  # One npm install into the folder at a time.
  set_tests_properties(review.${browser_test}_in_chromium PROPERTIES SKIP_RETURN_CODE 77 RESOURCE_LOCK review-browser)
endforeach()
# What an editor completes in an annotation, over LSP: state words in flow and block lists,
# relation keys after them (yaml-language-server, pinned in tests/editor/package-lock.json,
# installed by npm into the build folder; skipped when npm's registry cannot be reached).
add_test(NAME editor.completion_over_lsp
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/editor/completion_over_lsp.py
          ${PROJECT_SOURCE_DIR}/schemas ${PROJECT_BINARY_DIR}/editor-lsp)
set_tests_properties(editor.completion_over_lsp PROPERTIES SKIP_RETURN_CODE 77)

# The course's trees drawn: greek salad's 25 steps (optimal) and 35 (success-rate) among
# them, each page's goal in view in its first screenful (a screenshot, 1400 x 900).
if(EXISTS "${FOON_DATA_DIR}/foon-assignment/FOON.txt")
  add_test(NAME review.tree_pages_of_the_course_data
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/review/tree_pages.py $<TARGET_FILE:foon-retrieve>
            --method optimal --method success-rate ${FOON_DATA_DIR}/foon-assignment)
endif()
if(lab_subgraphs)
  add_test(NAME review.pages_of_the_lab_data
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/review/lab_pages.sh $<TARGET_FILE:foon-annotate> ${FOON_DATA_DIR})
endif()

# The shipped corpus: valid, merged, and every demo goal retrieved.
add_test(NAME corpus.shipped_annotations
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/shipped_annotations.sh
          $<TARGET_FILE:foon-annotate> $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve>)

# The bad-input corpus: every bad_input/<format>/<name>.expected is one case, run on the
# file <name> beside it or, for the large ones, written by generate_large.py first.
set(bad_input_large ${CMAKE_CURRENT_BINARY_DIR}/bad-input-large)
add_test(NAME bad_input.generate_large
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/generate_large.py ${bad_input_large})
set_tests_properties(bad_input.generate_large PROPERTIES FIXTURES_SETUP bad_input_large)
file(GLOB bad_input_cases CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bad_input/*/*.expected")
foreach(expected ${bad_input_cases})
  get_filename_component(folder ${expected} DIRECTORY)
  get_filename_component(format ${folder} NAME)
  get_filename_component(name ${expected} NAME_WLE)
  add_test(NAME bad_input.${format}.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/run_case.sh ${PROJECT_BINARY_DIR} ${expected} ${bad_input_large})
  set_tests_properties(bad_input.${format}.${name} PROPERTIES FIXTURES_REQUIRED bad_input_large TIMEOUT 60)
  if(FOON_SANITIZE)
    set_tests_properties(bad_input.${format}.${name} PROPERTIES ENVIRONMENT FOON_SANITIZED=1)
  endif()
endforeach()

# Nothing lost: a merge killed while writing, tools stopped by a full disk or by one output
# they cannot write, leave the old outputs as they were; devices, FIFOs and links given as
# outputs are written into or through, never replaced.
add_test(NAME nothing_lost.kill_during_write
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/nothing_lost/kill_during_write.py
          $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-synthetic>)
set_tests_properties(nothing_lost.kill_during_write PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
add_test(NAME nothing_lost.special_outputs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/nothing_lost/special_outputs.sh
          $<TARGET_FILE:foon-annotate> $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve>)
add_test(NAME nothing_lost.all_or_nothing
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/nothing_lost/all_or_nothing.sh
          $<TARGET_FILE:foon-annotate> $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve>)
add_test(NAME nothing_lost.full_disk
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/nothing_lost/full_disk.sh
          $<TARGET_FILE:foon-annotate> $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve>)
add_test(NAME corpus.any_threads
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/any_threads.sh
          $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve> $<TARGET_FILE:foon-synthetic> ${FOON_DATA_DIR})
set_tests_properties(corpus.any_threads PROPERTIES TIMEOUT 600)
add_test(NAME corpus.hierarchical_merge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/hierarchical_merge.sh
          $<TARGET_FILE:foon-annotate> $<TARGET_FILE:foon-merge> ${FOON_DATA_DIR})

# The bad-input corpus's pack files, made at test time from a valid pack (make_bad_packs.cc).
# Every fuzz target replays its seeds and the findings that were fixed (fuzz/).
foreach(target ${FOON_FUZZ_TARGETS})
  set(replay_inputs ${PROJECT_SOURCE_DIR}/fuzz/corpus/${target})
  if(EXISTS ${PROJECT_SOURCE_DIR}/fuzz/regressions/${target})
    list(APPEND replay_inputs ${PROJECT_SOURCE_DIR}/fuzz/regressions/${target})
  endif()
  add_test(NAME fuzz_replay.${target} COMMAND $<TARGET_FILE:replay_${target}> ${replay_inputs})
endforeach()

# Endless inputs (/dev/zero for every kind of input) and inputs past their limit.
add_test(NAME bad_input.endless_inputs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/endless_inputs.sh
          $<TARGET_FILE:foon-annotate> $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve>)
if(FOON_SANITIZE)
  set_tests_properties(bad_input.endless_inputs PROPERTIES ENVIRONMENT FOON_SANITIZED=1)
endif()
add_test(NAME bad_input.generate_packs COMMAND $<TARGET_FILE:make_bad_packs> ${bad_input_large})
set_tests_properties(bad_input.generate_packs PROPERTIES FIXTURES_SETUP bad_input_large)
add_test(NAME corpus.demonstrations
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/demonstrations.sh
          $<TARGET_FILE:foon-annotate> $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve>)
add_test(NAME corpus.pack_on_standard_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/pack_on_standard_input.sh
          $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve> ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME corpus.pack_round_trip
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/pack_round_trip.sh
          $<TARGET_FILE:foon-synthetic> $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve>)

# The packages, make install and examples/ against the installed library (not with the
# sanitizers: the example would link a library built for them).
if(NOT FOON_SANITIZE)
  add_test(NAME install.packages_and_example
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${FOON_DATA_DIR})
  set_tests_properties(install.packages_and_example PROPERTIES TIMEOUT 600)
  if(FOON_PYTHON)  # python3-foon too
    set_property(TEST install.packages_and_example APPEND PROPERTY ENVIRONMENT FOON_PYTHON_MODULE=1)
  endif()
endif()

# The man pages against --help, and the completion scripts, as built (cmake/install.cmake).
foreach(tool annotate merge retrieve)
  add_test(NAME man_page.foon-${tool}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/man_page_test.sh $<TARGET_FILE:foon-${tool}>
      ${PROJECT_BINARY_DIR}/man/foon-${tool}.1.gz)
endforeach()
add_test(NAME completion.bash COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/completion_test.sh ${PROJECT_BINARY_DIR}/completions)
# Every include of the library, the tools and python/ is one docs/architecture.md's table
# of layers allows, and each target links what it includes.
add_test(NAME layers.includes COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_includes.py ${PROJECT_SOURCE_DIR})
# Every relative link and anchor of README.md, docs/ and the other Markdown pages leads somewhere.
add_test(NAME readme.docs_links COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.py ${PROJECT_SOURCE_DIR})
add_test(NAME corpus.readme_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/readme_example.sh
          $<TARGET_FILE:foon-annotate> $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve>)
if(TARGET foon_python)  # the README's Python lines too
  set_property(TEST corpus.readme_example APPEND PROPERTY ENVIRONMENT FOON_PYTHON_DIR=$<TARGET_FILE_DIR:foon_python>)
endif()
add_test(NAME corpus.new_video
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/new_video.sh
          $<TARGET_FILE:foon-annotate> $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve>)
# The Makefile takes file names as data, makes every output of the annotations there are
# now, refuses two annotations of one video, and leaves drafts out until they are complete.
foreach(case hostile_names deleted_annotations duplicate_video_id drafts_left_out)
  add_test(NAME corpus.${case}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${case}.sh
            $<TARGET_FILE:foon-annotate> $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve>)
endforeach()
add_test(NAME corpus.progress
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/progress.sh
          $<TARGET_FILE:foon-merge> $<TARGET_FILE:foon-retrieve> $<TARGET_FILE:foon-synthetic> ${FOON_DATA_DIR})

# The Python module (python/), against the tools: pytest with Debian's Python.
if(FOON_PYTHON)
  add_test(NAME python.module
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.module PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:foon_python>;FOON_TOOLS=${PROJECT_BINARY_DIR};FOON_DATA_DIR=${FOON_DATA_DIR}")
endif()
