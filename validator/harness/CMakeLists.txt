fiatlux_library(harness SOURCES harness.cc uniforms.cc mesh.cc capture.cc cost.cc
                DEPS fiatlux_gl fiatlux_spec fiatlux_probes fiatlux_frontend glm::glm Threads::Threads)
