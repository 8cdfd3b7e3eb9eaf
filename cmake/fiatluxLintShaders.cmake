# fiatlux_lint_shaders(TARGET <target> VERT <vertex shader> FRAG <fragment shader>
#                      [SPEC <spec.json>] [SCENE <scene>] [HOST <C++ files or folders>...])
#
# A build step of <target>: `fiatlux lint` runs on the pair (and, with HOST, the host code's uniform
# lookups) before <target> builds, again whenever one of those files, the spec or fiatlux changes,
# and fails the build on errors. Its diagnostics are GCC-style (/abs/path/shader.frag:12:5: error:
# ...), so IDEs that read compiler output (Visual Studio Code, CLion, Qt Creator, Vim's quickfix)
# list them as clickable errors. Warnings are printed and do not fail the build. SPEC defaults to
# the bundled cse167.json; relative paths are taken from the calling CMakeLists.txt's folder.
# Needs the imported executable fiatlux::fiatlux (find_package(fiatlux)).
function(fiatlux_lint_shaders)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "TARGET;VERT;FRAG;SPEC;SCENE" "HOST")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "fiatlux_lint_shaders: unexpected arguments: ${ARG_UNPARSED_ARGUMENTS} "
                        "(expected TARGET, VERT, FRAG, and optionally SPEC, SCENE, HOST)")
  endif()
  foreach(required TARGET VERT FRAG)
    if(NOT ARG_${required})
      message(FATAL_ERROR "fiatlux_lint_shaders: ${required} is required")
    endif()
  endforeach()
  if(NOT TARGET ${ARG_TARGET})
    message(FATAL_ERROR "fiatlux_lint_shaders: TARGET ${ARG_TARGET} is not a target "
                        "(call it after add_executable/add_library)")
  endif()
  if(NOT TARGET fiatlux::fiatlux)
    message(FATAL_ERROR "fiatlux_lint_shaders: fiatlux::fiatlux is not defined "
                        "(call find_package(fiatlux REQUIRED) first)")
  endif()

  # Absolute paths, so the diagnostics name files an IDE can open from the build folder.
  set(args lint)
  set(depends "")
  foreach(kind VERT FRAG SPEC)
    if(NOT DEFINED ARG_${kind})
      continue()
    endif()
    cmake_path(ABSOLUTE_PATH ARG_${kind} BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE)
    if(NOT EXISTS ${ARG_${kind}} OR IS_DIRECTORY ${ARG_${kind}})
      message(FATAL_ERROR "fiatlux_lint_shaders: ${kind} ${ARG_${kind}} is not a file")
    endif()
    list(APPEND depends ${ARG_${kind}})
  endforeach()
  list(APPEND args ${ARG_VERT} ${ARG_FRAG})
  if(DEFINED ARG_SPEC)
    list(APPEND args --spec ${ARG_SPEC})
  endif()
  if(DEFINED ARG_SCENE)
    list(APPEND args --scene ${ARG_SCENE})
  endif()
  if(ARG_HOST)
    set(host "")
    foreach(path IN LISTS ARG_HOST)
      cmake_path(ABSOLUTE_PATH path BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE)
      if(IS_DIRECTORY ${path})
        # The files fiatlux walks in a folder; re-globbed at build time, so a new file re-lints.
        file(GLOB_RECURSE walked CONFIGURE_DEPENDS ${path}/*.cpp ${path}/*.cc ${path}/*.cxx
             ${path}/*.h ${path}/*.hpp)
        list(APPEND depends ${walked})
      elseif(EXISTS ${path})
        list(APPEND depends ${path})
      else()
        message(FATAL_ERROR "fiatlux_lint_shaders: HOST ${path} is neither a file nor a folder")
      endif()
      list(APPEND host ${path})
    endforeach()
    list(APPEND args --host ${host})
  endif()

  # One stamp per call (a target may lint several pairs), touched only when lint passes.
  string(MD5 key "${ARG_VERT};${ARG_FRAG}")
  string(SUBSTRING ${key} 0 8 key)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fiatlux)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/fiatlux/${ARG_TARGET}-${key}.lint-stamp)
  cmake_path(GET ARG_VERT FILENAME vert_name)
  cmake_path(GET ARG_FRAG FILENAME frag_name)
  add_custom_command(OUTPUT ${stamp}
    COMMAND fiatlux::fiatlux ${args}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${depends} $<TARGET_FILE:fiatlux::fiatlux>
    COMMENT "fiatlux: linting ${vert_name} ${frag_name}"
    VERBATIM)
  add_custom_target(${ARG_TARGET}_fiatlux_lint_${key} DEPENDS ${stamp})
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_fiatlux_lint_${key})
endfunction()
