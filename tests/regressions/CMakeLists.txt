# Crash regressions: every input a fuzz target once crashed on (tests/regressions/<target>/),
# replayed through the same entry points the libFuzzer executables call (fuzz/targets/), plus a
# test per input limit (validator/common/limits.h, docs/LIMITS.md). Inputs that crash glslang itself
# (tests/regressions/glslang/) are replayed in a child process: see replay_test.cc.
if(NOT TARGET fiatlux_report OR NOT TARGET fiatlux_hostlint)
  return()
endif()
find_package(GTest REQUIRED)
include(GoogleTest)
set(fuzz_dir ${PROJECT_SOURCE_DIR}/fuzz/targets)
add_executable(regressions replay_test.cc limits_seams_test.cc
               ${fuzz_dir}/fuzz_input.cc ${fuzz_dir}/fuzz_spec.cc ${fuzz_dir}/fuzz_lint.cc
               ${fuzz_dir}/fuzz_hostlint.cc ${fuzz_dir}/fuzz_report.cc)
target_include_directories(regressions PRIVATE ${fuzz_dir})
target_link_libraries(regressions PRIVATE fiatlux_report fiatlux_hostlint fiatlux_lint fiatlux_spec
                                          GTest::gtest GTest::gtest_main)
target_compile_definitions(regressions PRIVATE FIATLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
fiatlux_compile_options(regressions)
gtest_discover_tests(regressions TEST_PREFIX "regressions." PROPERTIES LABELS "regressions"
                     DISCOVERY_TIMEOUT 30)

# `fiatlux check --grid N`: limits::kMinGrid … kMaxGrid, refused as bad usage before anything runs.
if(TARGET fiatlux)
  foreach(grid 3 257)
    add_test(NAME regressions.limits.grid_${grid}
             COMMAND fiatlux check --grid ${grid} ${PROJECT_SOURCE_DIR}/shaders/reference/shader.vert
                     ${PROJECT_SOURCE_DIR}/shaders/reference/shader.frag)
    set_tests_properties(regressions.limits.grid_${grid} PROPERTIES LABELS "regressions;cli"
                         PASS_REGULAR_EXPRESSION "--grid: Value ${grid} not in range 4 to 256")
  endforeach()
  foreach(grid 4 256)  # the edges are accepted: --help after them runs nothing
    add_test(NAME regressions.limits.grid_${grid}_accepted COMMAND fiatlux check --grid ${grid} --help)
    set_tests_properties(regressions.limits.grid_${grid}_accepted PROPERTIES LABELS "regressions;cli")
  endforeach()
endif()
