fiatlux_library(grade SOURCES files.cc submissions.cc sandbox.cc result.cc outcome.cc summary.cc
                              progress.cc scheduler.cc runner.cc merge.cc grade_one.cc
                              submission_files.cc names.cc lock.cc dashboard.cc explain.cc
                              alloc_watch.cc
                DEPS fiatlux_check fiatlux_report fiatlux_spec fiatlux_lint
                     nlohmann_json::nlohmann_json)
# The allocator hook (alloc_hook.cc, grade/internal/alloc_watch.h): linked into the fiatlux executable
# only, whose grade-one child watches allocations; no library carries it.
add_library(fiatlux_alloc_hook OBJECT alloc_hook.cc)
target_include_directories(fiatlux_alloc_hook PRIVATE ${PROJECT_SOURCE_DIR}/validator)
fiatlux_compile_options(fiatlux_alloc_hook)
