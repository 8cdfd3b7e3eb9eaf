fiatlux_library(check SOURCES evaluate.cc evaluate_mesh.cc vertex_stage.cc score.cc check.cc mistakes.cc diagnose.cc
                        samples.cc
                DEPS fiatlux_harness fiatlux_lint fiatlux_model fiatlux_probes fiatlux_gl)
