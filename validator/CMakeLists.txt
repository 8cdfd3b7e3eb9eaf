# One library per seam; the CLI is a thin executable over them.
set(FIATLUX_SKIP_SEAMS "" CACHE STRING "Seams not to build (a ;-list), for partial builds")
foreach(seam common spec frontend draft lint hostlint gl model harness check report grade cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${seam}/CMakeLists.txt AND NOT seam IN_LIST FIATLUX_SKIP_SEAMS)
    add_subdirectory(${seam})
  endif()
endforeach()
