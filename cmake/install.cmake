# What `cmake --install` puts where, and the Debian packages `make deb` builds (CPack):
#   foon         the three tools, their man pages and bash completions, the schemas, the
#                segment maps
#   libfoon-dev  libfoon.a, its headers, the CMake package (find_package(foon), foon::foon)
#                and the pkg-config file (pkg-config --cflags --libs foon)
#   python3-foon the Python module (import foon), where Debian's Python finds it
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FOON_TOOLS foon-annotate foon-merge foon-retrieve)
install(TARGETS ${FOON_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
install(DIRECTORY schemas/ DESTINATION ${CMAKE_INSTALL_DATADIR}/foon/schemas COMPONENT tools)
install(DIRECTORY segments/ DESTINATION ${CMAKE_INSTALL_DATADIR}/foon/segments COMPONENT tools)

# The man pages are the tools' --help, made into pages by help2man (one source: the option
# tables), with what --help does not say from man/TOOL.h2m (examples, environment, files,
# see also); the "Exit status:" list of --help becomes the page's EXIT STATUS section. The
# completion scripts are what each tool prints for --bash-completion.
find_program(HELP2MAN help2man REQUIRED)
set(foon-annotate_name "turn video annotations (YAML) into FOON subgraphs")
set(foon-merge_name "merge FOON subgraphs into one universal FOON")
set(foon-retrieve_name "find task trees for goals in a FOON")
foreach(tool ${FOON_TOOLS})
  set(page ${PROJECT_BINARY_DIR}/man/${tool}.1)
  set(completion ${PROJECT_BINARY_DIR}/completions/${tool})
  add_custom_command(OUTPUT ${page}.gz ${completion}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man ${PROJECT_BINARY_DIR}/completions
    COMMAND ${HELP2MAN} --no-info --section=1 "--name=${${tool}_name}"
            --include=${PROJECT_SOURCE_DIR}/man/${tool}.h2m --output=${page} $<TARGET_FILE:${tool}>
    COMMAND sed -i "s/^\\.SS \"Exit status:\"$/.SH \"EXIT STATUS\"/" ${page}
    COMMAND gzip -n -9 -f ${page}
    COMMAND sh -c "\"$1\" --bash-completion > \"$2\"" sh $<TARGET_FILE:${tool}> ${completion}
    DEPENDS ${tool} ${PROJECT_SOURCE_DIR}/man/${tool}.h2m
    COMMENT "Man page and completion of ${tool}" VERBATIM)
  add_custom_target(${tool}-docs ALL DEPENDS ${page}.gz ${completion})
  install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT tools)
  install(FILES ${completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions COMPONENT tools)
endforeach()

# The library's layers (foon/CMakeLists.txt) and their public headers: a detail/ folder
# holds what is not part of the interface, and is left out.
install(TARGETS ${FOON_LIBRARIES} EXPORT foon-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY foon/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/foon COMPONENT dev FILES_MATCHING PATTERN "*.h"
  PATTERN detail EXCLUDE)
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/foon)
install(EXPORT foon-targets NAMESPACE foon:: DESTINATION ${config_dir} COMPONENT dev)
configure_package_config_file(cmake/foon-config.cmake.in ${PROJECT_BINARY_DIR}/foon-config.cmake
  INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/foon-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/foon-config.cmake ${PROJECT_BINARY_DIR}/foon-config-version.cmake
  DESTINATION ${config_dir} COMPONENT dev)
# The .pc file finds its prefix from where it lies, so that the tree can be moved.
file(RELATIVE_PATH FOON_PC_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(cmake/foon.pc.in ${PROJECT_BINARY_DIR}/foon.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/foon.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)

# The Python module goes where Debian's Python looks: /usr/lib/python3/dist-packages for
# the package (and a /usr prefix), PREFIX/lib/python3.X/dist-packages for any other prefix
# (/usr/local's is on Debian's path; another needs PYTHONPATH). The folder depends on the
# prefix the install is made for, which only the install itself knows (cmake --install
# --prefix, CPack's /usr), so the rule is code run then.
if(FOON_PYTHON)
  set(python_version ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})
  install(CODE "
    if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
      set(foon_python_dir lib/python3/dist-packages)
    else()
      set(foon_python_dir lib/python${python_version}/dist-packages)
    endif()
    file(INSTALL \"$<TARGET_FILE:foon_python>\" DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${foon_python_dir}\")
    if(CMAKE_INSTALL_DO_STRIP)
      execute_process(COMMAND \"${CMAKE_STRIP}\" --strip-unneeded
        \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/\${foon_python_dir}/$<TARGET_FILE_NAME:foon_python>\")
    endif()
  " COMPONENT python)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME foon)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "FOON toolchain maintainers <foon-toolchain@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "FOON toolchain: annotate cooking videos, merge FOONs, retrieve task trees")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # the build keeps its debugging information; the package need not
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL tools dev)
if(FOON_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME foon)
set(CPACK_DEBIAN_TOOLS_DESCRIPTION "the FOON tools: foon-annotate, foon-merge, foon-retrieve")
# The tools are linked statically; drawing needs dot, labels by meaning WordNet's database.
# So the package depends on nothing, and cpack says "CPACK_DEBIAN_PACKAGE_DEPENDS not set,
# the package will have no dependencies" (a STATUS line of CPackDeb for any empty Depends):
# true, and only a false dependency would silence it.
set(CPACK_DEBIAN_TOOLS_PACKAGE_RECOMMENDS "graphviz, wordnet-base")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME libfoon-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_DESCRIPTION "the FOON library (static), its headers, CMake and pkg-config files")
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libboost-graph-dev (>= 1.74), libyaml-dev, libxxhash-dev, libicu-dev, wordnet-dev, coinor-libcbc-dev")
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-foon)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(CPACK_DEBIAN_PYTHON_DESCRIPTION "the FOON library as a Python module: import foon")
# The module is built for one Python (its ABI tag is in the file's name) and links the
# shared libraries of what the tools hold statically.
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
  "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}~), python3 (<< ${Python3_VERSION_MAJOR}.${FOON_PYTHON_NEXT_MINOR}), libyaml-0-2, libxxhash0, libicu72, wordnet, coinor-libcbc3, libstdc++6")
set(CPACK_DEBIAN_PYTHON_PACKAGE_RECOMMENDS "graphviz, wordnet-base")
set(CPACK_COMPONENT_PYTHON_DESCRIPTION "the FOON library as a Python module: import foon")
set(CPACK_COMPONENT_TOOLS_DESCRIPTION "the FOON tools: foon-annotate, foon-merge, foon-retrieve")
set(CPACK_COMPONENT_DEV_DESCRIPTION "the FOON library (static), its headers, CMake and pkg-config files")
include(CPack)
