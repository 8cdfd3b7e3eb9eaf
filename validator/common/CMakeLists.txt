fiatlux_library(common SOURCES diagnostics.cc location.cc source.cc stages.cc strings.cc)
