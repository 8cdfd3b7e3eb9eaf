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
