set(cli_sources main.cc common.cc lint_command.cc check_command.cc grade_command.cc spec_command.cc
                spec_settle.cc explain_command.cc)
add_executable(fiatlux ${cli_sources})
target_link_libraries(fiatlux PRIVATE fiatlux_alloc_hook fiatlux_lint fiatlux_hostlint fiatlux_gl fiatlux_report fiatlux_spec fiatlux_check fiatlux_grade fiatlux_draft CLI11::CLI11)
target_include_directories(fiatlux PRIVATE ${PROJECT_SOURCE_DIR}/validator)
# The installed specs' folder relative to the installed binary (../share/fiatlux/specs), looked up
# first; the source tree's specs/ is the fallback for a build-tree binary.
file(RELATIVE_PATH fiatlux_installed_spec_dir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/fiatlux/specs)
target_compile_definitions(fiatlux PRIVATE
  FIATLUX_DEFAULT_SPEC_DIR="${PROJECT_SOURCE_DIR}/specs" FIATLUX_VERSION="${PROJECT_VERSION}"
  FIATLUX_INSTALLED_SPEC_DIR="${fiatlux_installed_spec_dir}")
# build/fiatlux, where the README says it is.
set_target_properties(fiatlux PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
fiatlux_compile_options(fiatlux)
