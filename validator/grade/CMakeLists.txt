fiatlux_library(grade SOURCES files.cc submissions.cc sandbox.cc result.cc outcome.cc summary.cc
                              progress.cc scheduler.cc runner.cc merge.cc grade_one.cc
                              submission_files.cc names.cc lock.cc dashboard.cc explain.cc
                              alloc_watch.cc
                DEPS fiatlux_check fiatlux_report fiatlux_spec fiatlux_lint
                     nlohmann_json::nlohmann_json)
