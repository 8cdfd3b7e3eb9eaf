# One place for the warnings and options every fiatlux target is built with.
function(fiatlux_compile_options target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                              -Wnon-virtual-dtor -Wold-style-cast -Wimplicit-fallthrough>)
  if(FIATLUX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# fiatlux_library(NAME SOURCES... [DEPS ...] [PRIVATE_DEPS ...]): one library per seam, named
# fiatlux_<NAME>, its headers included as "NAME/header.h" from validator/.
function(fiatlux_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(fiatlux_${name} STATIC ${ARG_SOURCES})
  target_include_directories(fiatlux_${name} PUBLIC ${PROJECT_SOURCE_DIR}/validator
                                                     ${PROJECT_SOURCE_DIR})
  target_link_libraries(fiatlux_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  fiatlux_compile_options(fiatlux_${name})
endfunction()

# FIATLUX_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer over every target configured after
# this (build-asan, `make test`); FIATLUX_FUZZ adds libFuzzer's coverage instrumentation (fuzz/).
# UB aborts rather than printing and going on, so a test or a fuzz run fails on it. The vptr check
# is off: it needs the typeinfo of glslang's classes, and Debian builds glslang without RTTI.
if(FIATLUX_SANITIZE OR FIATLUX_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-sanitize=vptr -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # GCC 12's false positives in <regex> under ASan
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(FIATLUX_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
