# The reference light model: pure double-precision functions over GLM, no GL and no other fiatlux
# library, so that every other seam (check, report, probes) can use it freely.
fiatlux_library(model SOURCES reference.cc tolerance.cc float_range.cc variant.cc half.cc DEPS glm::glm)
