# libFuzzer targets (FIATLUX_FUZZ=ON, clang only): one executable per parser fiatlux exposes to
# untrusted input, built with -fsanitize=fuzzer,address,undefined over our code (the libraries get
# fuzzer-no-link + ASan + UBSan from cmake/FiatluxOptions.cmake); Debian's glslang is linked as it
# is, uninstrumented. `scripts/fuzz TARGET SECONDS` runs them (docs/FUZZING.md).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FIATLUX_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(fuzz_libs_spec fiatlux_spec fiatlux_lint)
set(fuzz_libs_lint fiatlux_lint fiatlux_report)
set(fuzz_libs_hostlint fiatlux_hostlint fiatlux_lint)
set(fuzz_libs_report fiatlux_report fiatlux_check)

foreach(target spec lint hostlint report)
  add_executable(fuzz_${target} targets/fuzz_${target}.cc targets/fuzz_input.cc)
  target_link_libraries(fuzz_${target} PRIVATE ${fuzz_libs_${target}})
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/targets)
  target_compile_definitions(fuzz_${target} PRIVATE FIATLUX_LIBFUZZER
                             FIATLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  fiatlux_compile_options(fuzz_${target})
endforeach()
add_custom_target(fuzz DEPENDS fuzz_spec fuzz_lint fuzz_hostlint fuzz_report)
