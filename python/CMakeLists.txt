# The Python module `foon` (docs/python.md), with pybind11 (Debian's pybind11-dev) against
# Debian's Python: it is built into build/python/foon.cpython-*.so and packaged as
# python3-foon. It links the tools' own libraries, so that Python gives the tools' answers.
pybind11_add_module(foon_python MODULE module.cc objects.cc retriever.cc segments.cc)
# foon.segments' maps when the module is not installed (then they are in PREFIX/share/foon/segments).
target_compile_definitions(foon_python PRIVATE FOON_SEGMENT_MAPS="${PROJECT_SOURCE_DIR}/segments")
set_target_properties(foon_python PROPERTIES OUTPUT_NAME foon FOON_SHARED_DEPENDENCIES ON)
target_link_libraries(foon_python PRIVATE foon)
# pybind11 makes the module's own symbols hidden; the warnings of its headers are not ours.
target_compile_options(foon_python PRIVATE -Wno-shadow -Wno-conversion)
