cmake_minimum_required(VERSION 3.20)
project(foon VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(FOON_BUILD_TESTS "Build the tests" ON)
option(FOON_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
option(FOON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOON_FUZZ "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)
option(FOON_TSAN "Build with ThreadSanitizer (make test-tsan)" OFF)
option(FOON_PYTHON "Build the Python module (python/; needs pybind11-dev and python3-dev)" ON)
# The public FOON data the dataset tests read; it is never copied into the project.
set(FOON_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH "The shared FOON data folder")

# The tools are linked statically where the sanitizers allow it: a small query (the
# course's data, five goals) takes a few milliseconds, and loading libstdc++ and the other
# shared libraries at start-up costs as much again on this kind of machine.
option(FOON_STATIC "Link the executables statically" ON)
set(FOON_TOOL_LINK_OPTIONS "")
if(FOON_STATIC AND NOT FOON_SANITIZE AND NOT FOON_FUZZ AND NOT FOON_TSAN)
  set(FOON_TOOL_LINK_OPTIONS -static)
  set(CMAKE_FIND_LIBRARY_SUFFIXES .a)  # libyaml.a, libxxhash.a
endif()
find_package(Boost 1.74 REQUIRED)  # Boost.Graph is header-only
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# libyaml (Debian's libyaml-dev) reads every YAML input (foon/formats/yaml_tree.h says why not yaml-cpp).
find_path(LIBYAML_INCLUDE_DIR yaml.h REQUIRED)
find_library(LIBYAML_LIBRARY yaml REQUIRED)
# xxHash (Debian's libxxhash-dev): a fast hash that is the same on every machine, so that
# the hash tables of a pack file can be stored in it.
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED)
find_library(XXHASH_LIBRARY xxhash REQUIRED)
# WordNet's C library (Debian's wordnet-dev), linked in: the meaning of labels, for the
# merger's suggestions and the retriever's substitutes (foon/meaning/wordnet.h). Its database
# (wordnet-base) is read at run time and may be missing.
find_path(WORDNET_INCLUDE_DIR wn.h REQUIRED)
find_library(WORDNET_LIBRARY wordnet REQUIRED)
# ICU's common library (Debian's libicu-dev): Unicode normalisation, so that labels are
# compared in NFC (foon/util/unicode.h). Its NFC data is compiled into libicuuc, so the
# static tools need neither libicudata (30 MB) nor any file at run time.
find_path(ICU_INCLUDE_DIR unicode/normalizer2.h REQUIRED)
find_library(ICU_UC_LIBRARY icuuc REQUIRED)
# COIN-OR CBC (Debian's coinor-libcbc-dev): the integer programmes that prove optimal's
# trees where the hitting sets alone take too long (foon/search/support_programme.h).
# CoinUtils' archive needs LAPACK, BLAS, the Fortran run-time library they are written
# against (libgfortran, libquadmath), bzip2 and zlib; the shared libraries name their own.
find_path(CBC_INCLUDE_DIR coin/CbcModel.hpp REQUIRED)
set(COIN_LIBRARIES "")
foreach(library Cbc Cgl OsiClp Clp Osi CoinUtils)
  find_library(COIN_${library}_LIBRARY ${library} REQUIRED)
  list(APPEND COIN_LIBRARIES COIN_${library})
endforeach()
set(COIN_ARCHIVE_DEPENDENCIES "")
if(COIN_CoinUtils_LIBRARY MATCHES "\\.a$")
  foreach(library lapack blas gfortran quadmath bz2 z)
    find_library(COIN_ARCHIVE_${library} ${library} REQUIRED
      HINTS ${CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES})
    list(APPEND COIN_ARCHIVE_DEPENDENCIES "$<$<NOT:$<BOOL:$<TARGET_PROPERTY:FOON_SHARED_DEPENDENCIES>>>:${COIN_ARCHIVE_${library}}>")
  endforeach()
endif()
# The static tools link these four as archives (FOON_STATIC). A shared object, the Python
# module, cannot hold Debian's libwordnet.a (not position-independent code): a target with
# the property FOON_SHARED_DEPENDENCIES set links each one's shared library instead.
foreach(dependency LIBYAML XXHASH WORDNET ICU_UC ${COIN_LIBRARIES})
  set(archive ${${dependency}_LIBRARY})
  string(REGEX REPLACE "\\.a$" ".so" shared ${archive})
  set(${dependency}_LIBRARY "$<IF:$<BOOL:$<TARGET_PROPERTY:FOON_SHARED_DEPENDENCIES>>,${shared},${archive}>")
endforeach()

# The Python module, when it is built, links the libraries into a shared object: they are
# then position-independent code, and calls between them stay direct (no interposition,
# which a program never uses), so that the tools are as fast.
# (Not under a sanitizer: its run-time library would have to be loaded before Python.)
if(FOON_PYTHON AND NOT FOON_FUZZ AND NOT FOON_SANITIZE AND NOT FOON_TSAN)
  # Debian's Python, whose packages (python3-pytest) the tests use, before any other on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(STATUS "Python module not built: pybind11-dev and python3-dev are needed (scripts/install-deps)")
    set(FOON_PYTHON OFF)
  endif()
  math(EXPR FOON_PYTHON_NEXT_MINOR "${Python3_VERSION_MINOR} + 1")
else()
  set(FOON_PYTHON OFF)
endif()
if(FOON_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(FOON_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(FOON_SANITIZE ON)
endif()
if(FOON_TSAN)
  # A FOON and a search Problem are shared by threads (foon/core/foon.h): any data race is
  # a finding.
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(FOON_SANITIZE)
  # Any finding stops the program, so that a test with one fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

add_subdirectory(foon)
add_subdirectory(cli)
add_subdirectory(annotator)
add_subdirectory(merger)
add_subdirectory(retriever)
if(FOON_PYTHON)
  add_subdirectory(python)
endif()
# The bad pack files of the bad-input corpus and the pack fuzzer's seeds (tests/tools/).
add_executable(make_bad_packs tests/tools/make_bad_packs.cc)
target_link_libraries(make_bad_packs PRIVATE foon foon_test_support)
target_link_options(make_bad_packs PRIVATE ${FOON_TOOL_LINK_OPTIONS})

add_subdirectory(tests/support)
add_subdirectory(fuzz)
include(cmake/install.cmake)

# What `make` builds: the tools, their man pages and completions, and the Python module;
# the tests and benchmarks are built by `make test` and `make bench` (the whole build).
add_custom_target(tools)
add_dependencies(tools foon-annotate foon-merge foon-retrieve foon-annotate-docs foon-merge-docs foon-retrieve-docs)
if(FOON_PYTHON)
  add_dependencies(tools foon_python)
endif()

if(FOON_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# bench/ holds the synthetic FOON generator (used by tests too) and the benchmarks.
add_subdirectory(bench)
