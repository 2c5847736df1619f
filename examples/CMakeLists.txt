# Builds the examples (retrieve_tree.cc, loops.cc) against an installed FOON library:
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=/usr/local   (where it is installed)
#   cmake --build build-example && build-example/retrieve_tree examples/tea/foon.txt \
#     examples/tea/kitchen.json examples/tea/goals.json
cmake_minimum_required(VERSION 3.20)
project(foon-example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(foon 0.1 REQUIRED)
add_executable(retrieve_tree retrieve_tree.cc)
target_link_libraries(retrieve_tree PRIVATE foon::foon)

# Boost.Graph's strong_components on a FOON's network: its loops.
#   build-example/loops ../shared/data/foon-assignment/FOON.txt
add_executable(loops loops.cc)
target_link_libraries(loops PRIVATE foon::foon)

# What the three tools do in turn, through the library: a video's annotation merged with a
# FOON, a goal found by its label, its plan.
#   build-example/annotate_merge_retrieve examples/tea/sweet-tea.yaml examples/tea/foon.txt \
#     examples/tea/kitchen-with-honey.json tea
add_executable(annotate_merge_retrieve annotate_merge_retrieve.cc)
target_link_libraries(annotate_merge_retrieve PRIVATE foon::foon)
