fiatlux_library(draft SOURCES draft.cc expression.cc flat.cc guess_marks.cc reflected.cc source_hints.cc spec_writer.cc transforms_writer.cc
                DEPS fiatlux_frontend fiatlux_spec nlohmann_json::nlohmann_json)
