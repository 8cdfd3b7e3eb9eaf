# Golden files for every report format (tests/golden/run; regenerate with scripts/regen-goldens),
# and the HTML report in a real browser (headless Chromium; skipped where it cannot run).
add_test(NAME golden.reports COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run
                                     $<TARGET_FILE:fiatlux> ${PROJECT_SOURCE_DIR})
set_tests_properties(golden.reports PROPERTIES LABELS "golden;gl" ENVIRONMENT "NO_COLOR=1"
                     TIMEOUT 300)
add_test(NAME golden.html_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_check
                                          $<TARGET_FILE:fiatlux> ${PROJECT_SOURCE_DIR})
set_tests_properties(golden.html_browser PROPERTIES LABELS "golden;gl;browser"
                     ENVIRONMENT "NO_COLOR=1" SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME golden.cli_outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_outputs
                                         $<TARGET_FILE:fiatlux> ${PROJECT_SOURCE_DIR})
set_tests_properties(golden.cli_outputs PROPERTIES LABELS "golden;gl" TIMEOUT 300)
