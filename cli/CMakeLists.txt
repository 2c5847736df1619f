# What the three tools' main() functions share: the option parser (CLI11, header-only:
# Debian's libcli11-dev) and the one place where errors become an exit code. Not part of
# the installed library: it is the tools' command line, not the FOON's.
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
add_library(foon_cli STATIC command_line.cc run_tool.cc)
target_include_directories(foon_cli PRIVATE ${CLI11_INCLUDE_DIR})
target_compile_definitions(foon_cli PRIVATE FOON_VERSION="${PROJECT_VERSION}")
target_link_libraries(foon_cli PUBLIC foon_util)
