find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: tests/unit/<seam>/*_test.cc become one executable per seam, linked with
# fiatlux_<seam>, each test registered with ctest under the label of its seam.
set(fiatlux_gl_test_seams gl harness check report grade)
file(GLOB seam_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${seam_dirs})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(seam ${dir} NAME)
  file(GLOB test_sources CONFIGURE_DEPENDS ${dir}/*_test.cc)
  if(NOT test_sources OR NOT TARGET fiatlux_${seam})
    continue()
  endif()
  add_executable(unit_${seam} ${test_sources})
  target_link_libraries(unit_${seam} PRIVATE fiatlux_${seam} GTest::gtest GTest::gtest_main)
  # The seams whose tests make GL contexts: the driver environment the CLI sets, set before main.
  if(seam IN_LIST fiatlux_gl_test_seams)
    target_sources(unit_${seam} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/driver_environment.cc)
    target_link_libraries(unit_${seam} PRIVATE fiatlux_gl)
  endif()
  if(EXISTS ${dir}/extra_libs.cmake)
    include(${dir}/extra_libs.cmake)
  endif()
  target_compile_definitions(unit_${seam} PRIVATE
    FIATLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FIATLUX_BINARY_DIR="${PROJECT_BINARY_DIR}")
  fiatlux_compile_options(unit_${seam})
  gtest_discover_tests(unit_${seam} TEST_PREFIX "${seam}." PROPERTIES LABELS "${seam}"
                       DISCOVERY_TIMEOUT 30)
endforeach()

foreach(sub spec lint e2e golden mutants grade integration architecture)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
