# The seams' dependencies (docs/ARCHITECTURE.md, its ```dependencies block): every include between
# seams under validator/ and probes/ must be an allowed edge. The fixture tree shows the check
# fails, and names the file, the line and the edge, on a forbidden one; on a table with a cycle;
# and on a row that breaks a `!` rule.
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py)
set(fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixture)
add_test(NAME architecture.includes_follow_the_table
         COMMAND /usr/bin/python3 ${check} ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.forbidden_edge_fails
         COMMAND /usr/bin/python3 ${check} ${fixture})
add_test(NAME architecture.forbidden_edge_named
         COMMAND /usr/bin/python3 ${check} ${fixture})
add_test(NAME architecture.table_cycle_fails
         COMMAND /usr/bin/python3 ${check} ${fixture} --doc ${fixture}/docs/CYCLE.md)
add_test(NAME architecture.table_breaking_a_rule_fails
         COMMAND /usr/bin/python3 ${check} ${fixture} --doc ${fixture}/docs/REACH.md)
# A seam's internal headers (seam/internal/): gl may include common, never common/internal/; the
# tests of lint may not either, common's own tests may (the fixture's tests/unit/common is not named).
add_test(NAME architecture.internal_header_named
         COMMAND /usr/bin/python3 ${check} ${fixture})
add_test(NAME architecture.internal_header_from_tests_named
         COMMAND /usr/bin/python3 ${check} ${fixture})
add_test(NAME architecture.internal_header_of_own_tests_allowed
         COMMAND /usr/bin/python3 ${check} ${fixture})
# A `~ seam -> seam` rule follows the includes themselves: lint's rule.cc reaches gl's header,
# which the fixture's HIDDEN.md forbids although its table lets lint include gl.
add_test(NAME architecture.hidden_reach_named
         COMMAND /usr/bin/python3 ${check} ${fixture} --doc ${fixture}/docs/HIDDEN.md)
set_tests_properties(architecture.hidden_reach_named PROPERTIES PASS_REGULAR_EXPRESSION
                     "validator/lint/rule\\.cc: lint reaches gl through gl/backend\\.h, which the rule at line 8 forbids")
set_tests_properties(architecture.forbidden_edge_fails PROPERTIES WILL_FAIL TRUE)
# The exit status is ignored by these (forbidden_edge_fails holds it): the message must name the
# include's file:line and the edge, the cycle, the rule broken.
set_tests_properties(architecture.forbidden_edge_named PROPERTIES PASS_REGULAR_EXPRESSION
                     "validator/lint/rule\\.cc:3: lint -> gl \\(\"gl/backend\\.h\"\\) is not in the dependency table")
set_tests_properties(architecture.table_cycle_fails PROPERTIES PASS_REGULAR_EXPRESSION
                     "dependency table: a cycle common -> lint -> common")
set_tests_properties(architecture.table_breaking_a_rule_fails PROPERTIES PASS_REGULAR_EXPRESSION
                     "'lint' reaches 'gl', which the rule at line 7 forbids")
set_tests_properties(architecture.internal_header_named PROPERTIES PASS_REGULAR_EXPRESSION
                     "validator/gl/draw\\.cc:2: gl includes common's internal header \"common/internal/detail\\.h\"")
set_tests_properties(architecture.internal_header_from_tests_named PROPERTIES PASS_REGULAR_EXPRESSION
                     "tests/unit/lint/detail_test\\.cc:2: tests/unit/lint includes common's internal header")
set_tests_properties(architecture.internal_header_of_own_tests_allowed PROPERTIES
                     PASS_REGULAR_EXPRESSION "check_includes: 3 problem\\(s\\)"
                     FAIL_REGULAR_EXPRESSION "tests/unit/common/")
set_tests_properties(architecture.includes_follow_the_table architecture.forbidden_edge_fails
                     architecture.forbidden_edge_named architecture.table_cycle_fails
                     architecture.table_breaking_a_rule_fails architecture.internal_header_named
                     architecture.internal_header_from_tests_named
                     architecture.internal_header_of_own_tests_allowed
                     architecture.hidden_reach_named PROPERTIES LABELS "architecture")
