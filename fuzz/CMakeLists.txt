# The fuzz targets. With FOON_FUZZ (clang): libFuzzer executables fuzz_TARGET, run by
# `make fuzz` (fuzz/run.sh). Always: replay_TARGET, the same target as a plain program that
# the tests run on the target's seeds (fuzz/corpus/TARGET) and findings
# (fuzz/regressions/TARGET).
set(FOON_FUZZ_TARGETS text_reader json_reader annotation kitchen pack pack_structure labels)
foreach(target ${FOON_FUZZ_TARGETS})
  if(FOON_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cc)
    target_link_libraries(fuzz_${target} PRIVATE foon foon_test_support foon_merge foon_retrieve)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(replay_${target} fuzz_${target}.cc replay_main.cc)
    target_link_libraries(replay_${target} PRIVATE foon foon_test_support foon_merge foon_retrieve)
  endif()
endforeach()
set(FOON_FUZZ_TARGETS ${FOON_FUZZ_TARGETS} PARENT_SCOPE)
