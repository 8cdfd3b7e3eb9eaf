cmake_minimum_required(VERSION 3.25)
project(fiatlux VERSION 0.1.0 DESCRIPTION "Validates and autogrades Phong-lighting GLSL shaders"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FIATLUX_BUILD_TESTS "Build the test suite" ON)
option(FIATLUX_WERROR "Treat compiler warnings as errors" OFF)
option(FIATLUX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FIATLUX_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies the sanitizers)" OFF)

include(cmake/FiatluxOptions.cmake)

find_package(glslang CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

# Where the binary finds the bundled specs when run from the build tree.
set(FIATLUX_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
include(GNUInstallDirs)  # before validator/: the CLI finds the installed specs relative to bin/

add_subdirectory(validator)
add_subdirectory(probes)
add_subdirectory(bench)
if(FIATLUX_FUZZ)
  add_subdirectory(fuzz)
endif()
# cmake --install, the CMake package (find_package(fiatlux)) and the Debian package (cpack).
include(cmake/FiatluxInstall.cmake)

if(FIATLUX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/regressions)
endif()
