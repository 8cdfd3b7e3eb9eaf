# `fiatlux grade` end to end (each script says what it proves). Unit tests: tests/unit/grade.
set(grade_tests grade_hostile grade_hostile_class grade_deterministic grade_load command_limits grade_resume grade_shard grade_scene grade_web dashboard_browser autograder_gradescope
                autograder_prairielearn)
foreach(name ${grade_tests})
  add_test(NAME grade.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh $<TARGET_FILE:fiatlux>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(grade.${name} PROPERTIES LABELS "grade;gl" TIMEOUT 240
                       ENVIRONMENT "NO_COLOR=1")
endforeach()
