fiatlux_library(report SOURCES lint_report.cc check_report.cc score.cc
                DEPS fiatlux_common fiatlux_check nlohmann_json::nlohmann_json)
