fiatlux_library(lint SOURCES lint.cc rule_catalog.cc rule_version.cc rule_uniforms.cc
                             rule_attributes.cc rule_interface.cc rule_precision.cc
                DEPS fiatlux_common fiatlux_spec fiatlux_frontend)
