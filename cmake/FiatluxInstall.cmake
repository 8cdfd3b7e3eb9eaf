# What `cmake --install` puts where (GNU layout), the CMake package a user's project finds with
# find_package(fiatlux), and the Debian package CPack builds (cpack -G DEB). docs/INTEGRATIONS.md.
#
#   <prefix>/bin/fiatlux                      the CLI (finds the specs below, relative to itself)
#   <prefix>/share/fiatlux/specs/             the bundled specs and their schema
#   <prefix>/lib/cmake/fiatlux/               fiatluxConfig.cmake, its version file, the imported
#                                             executable fiatlux::fiatlux, fiatlux_lint_shaders()
if(NOT TARGET fiatlux)  # a partial build (FIATLUX_SKIP_SEAMS=cli) has nothing to install
  return()
endif()
include(CMakePackageConfigHelpers)
# `make install` and cpack install what has been built (cmake --build first) rather than building
# every target, the tests and benchmarks included, before each package.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(FIATLUX_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fiatlux CACHE STRING
    "Where the CMake package files go, relative to the prefix")
set(FIATLUX_INSTALL_SPECDIR ${CMAKE_INSTALL_DATADIR}/fiatlux/specs)

install(TARGETS fiatlux EXPORT fiatluxTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/specs/ DESTINATION ${FIATLUX_INSTALL_SPECDIR})
install(EXPORT fiatluxTargets NAMESPACE fiatlux:: DESTINATION ${FIATLUX_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fiatluxConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/fiatluxConfig.cmake
  INSTALL_DESTINATION ${FIATLUX_INSTALL_CMAKEDIR}
  PATH_VARS FIATLUX_INSTALL_SPECDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/fiatluxConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)  # 0.x: a minor release may break
install(FILES ${PROJECT_BINARY_DIR}/package/fiatluxConfig.cmake
              ${PROJECT_BINARY_DIR}/package/fiatluxConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/fiatluxLintShaders.cmake
        DESTINATION ${FIATLUX_INSTALL_CMAKEDIR})

# The Debian package: cpack --config <build>/CPackConfig.cmake -G DEB -> fiatlux_<version>_<arch>.deb,
# installed with `apt install ./fiatlux_*.deb`. Depends: the shared libraries the binary links
# (found by dpkg-shlibdeps: libc6, libstdc++6, libgcc-s1, libegl1, libpng16-16) plus what is
# opened at run time, which no linker records: libOSMesa (dlopen'ed by the OSMesa backend, so that
# lint does not pay for loading it) and the Mesa drivers libEGL and OSMesa load (fiatlux check on
# a machine without a GPU renders with llvmpipe). glslang, nlohmann-json and CLI11 are linked in.
set(FIATLUX_PACKAGE_CONTACT "fiatlux maintainers" CACHE STRING
    "The Debian package's Maintainer field")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME fiatlux)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "${FIATLUX_PACKAGE_CONTACT}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "fiatlux lints a vertex + fragment shader pair against a JSON spec of the light model\n\
(uniform names and types, the stage interface, the host code's lookups) and checks every\n\
lighting term in a headless GL driver against a double-precision reference.")
include(CPack)
