# A student's lighting project in miniature: a C++ program and its shader pair, linted by fiatlux as
# a build step. tests/integration/sample_project.sh configures and builds it against an installed
# fiatlux (CMAKE_PREFIX_PATH), then breaks a shader and expects the build to fail.
cmake_minimum_required(VERSION 3.20)
project(fiatlux_sample LANGUAGES CXX)

find_package(fiatlux 0.1 REQUIRED)

add_executable(lighting src/main.cpp)
fiatlux_lint_shaders(TARGET lighting
  SPEC ${fiatlux_SPEC_DIR}/cse167.json
  VERT shaders/shader.vert
  FRAG shaders/shader.frag
  HOST src)
