# Installing, packaging, and the build, CI and editor integrations (docs/INTEGRATIONS.md), each
# exercised for real against this build: label "integration". The install test leaves a prefix
# that the sample-project test (find_package + fiatlux_lint_shaders) builds against.
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(here ${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME integration.install
         COMMAND bash ${here}/install.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${work}/install)
set_tests_properties(integration.install PROPERTIES FIXTURES_SETUP fiatlux_installed)

add_test(NAME integration.sample_project
         COMMAND bash ${here}/sample_project.sh ${CMAKE_COMMAND} ${work}/install/prefix
                 ${here}/sample-project ${work}/sample "${CMAKE_GENERATOR}")
set_tests_properties(integration.sample_project PROPERTIES FIXTURES_REQUIRED fiatlux_installed)

add_test(NAME integration.deb
         COMMAND bash ${here}/deb.sh ${CMAKE_CPACK_COMMAND} ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${work}/deb "${CMAKE_GENERATOR}")

add_test(NAME integration.ci_templates
         COMMAND /usr/bin/python3 ${here}/ci_templates.py $<TARGET_FILE:fiatlux> ${PROJECT_SOURCE_DIR}
                 ${work}/ci)

add_test(NAME integration.pre_commit
         COMMAND bash ${here}/pre_commit.sh $<TARGET_FILE:fiatlux> ${PROJECT_SOURCE_DIR} ${work}/pre-commit)
set_tests_properties(integration.pre_commit PROPERTIES SKIP_RETURN_CODE 77)

set_tests_properties(integration.install integration.sample_project integration.deb
                     integration.ci_templates integration.pre_commit
                     PROPERTIES LABELS "integration" ENVIRONMENT "NO_COLOR=1" TIMEOUT 180)
