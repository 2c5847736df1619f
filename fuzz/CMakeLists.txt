# libFuzzer targets (clang only): configure a build with
#   -DCMAKE_CXX_COMPILER=clang++ -DFOON_FUZZ=ON
# and `make fuzz` runs each for FUZZ_SECONDS on seeds from the tests.
foreach(target text_reader json_reader annotation kitchen pack)
  add_executable(fuzz_${target} fuzz_${target}.cc)
  target_link_libraries(fuzz_${target} PRIVATE foon foon_annotate)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
