fiatlux_library(report SOURCES lint_report.cc check_report.cc
                DEPS fiatlux_common fiatlux_check nlohmann_json::nlohmann_json)
