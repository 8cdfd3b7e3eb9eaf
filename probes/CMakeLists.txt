# The probe catalogue: data plus one small generator per file.
fiatlux_library(probes SOURCES probe.cc catalogue.cc diffuse.cc specular.cc attenuation.cc
                               spot.cc scene.cc mesh.cc extremes.cc elements.cc fit.cc
                               fit_colours.cc
                DEPS fiatlux_model glm::glm)
