fiatlux_library(common SOURCES diagnostics.cc embedded.cc glsl_version.cc location.cc source.cc stages.cc
                        strings.cc)
