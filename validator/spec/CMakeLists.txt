fiatlux_library(spec SOURCES spec.cc spec_loader.cc fixed_function.cc spec_names.cc spec_sections.cc scenes.cc spec_reader.cc json_positions.cc
                DEPS fiatlux_common nlohmann_json::nlohmann_json)
