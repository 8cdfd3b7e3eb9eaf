add_test(NAME spec.schema_matches_bundled_specs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validate_schema.py ${PROJECT_SOURCE_DIR})
set_tests_properties(spec.schema_matches_bundled_specs PROPERTIES LABELS "spec")
