fiatlux_library(report SOURCES lint_report.cc
                DEPS fiatlux_common nlohmann_json::nlohmann_json)
