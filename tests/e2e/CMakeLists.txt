add_test(NAME e2e.lint_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint_cli.sh
                                   $<TARGET_FILE:fiatlux> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.lint_cli PROPERTIES LABELS "e2e;lint" ENVIRONMENT "NO_COLOR=1")
add_test(NAME e2e.check_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.sh
                                    $<TARGET_FILE:fiatlux> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.check_cli PROPERTIES LABELS "e2e;gl" ENVIRONMENT "NO_COLOR=1")
add_test(NAME e2e.jit_levels COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/jit_levels.sh
                                     $<TARGET_FILE:fiatlux> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.jit_levels PROPERTIES LABELS "e2e;gl" ENVIRONMENT "NO_COLOR=1")
add_test(NAME e2e.spec_init_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spec_init_cli.sh
                                        $<TARGET_FILE:fiatlux> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.spec_init_cli PROPERTIES LABELS "e2e;cli;gl" ENVIRONMENT "NO_COLOR=1" TIMEOUT 600)
