find_package(PNG REQUIRED)
fiatlux_library(report SOURCES lint_report.cc check_report.cc cost_report.cc score.cc
                               atomic_write.cc xml.cc term_text.cc png.cc renders.cc plots.cc
                               gradescope.cc prairielearn.cc junit.cc sarif.cc formats.cc
                               html_report.cc html_sections.cc html_style.cc
                               residual_plot.cc
                DEPS fiatlux_common fiatlux_check nlohmann_json::nlohmann_json
                PRIVATE_DEPS PNG::PNG)
