fiatlux_library(frontend SOURCES compile.cc reflect.cc info_log.cc
                DEPS fiatlux_common
                PRIVATE_DEPS glslang::glslang glslang::glslang-default-resource-limits)
