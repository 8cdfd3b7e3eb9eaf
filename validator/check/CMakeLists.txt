fiatlux_library(check SOURCES evaluate.cc evaluate_mesh.cc vertex_stage.cc score.cc check.cc prefetch.cc source_variants.cc driver_version.cc lint_links.cc mistakes.cc substitutions.cc diagnose.cc fitted.cc sample_setting.cc wording.cc precision.cc
                        cost.cc cost_spirv.cc
                        samples.cc
                DEPS fiatlux_harness fiatlux_lint fiatlux_model fiatlux_probes fiatlux_gl
                # cost_spirv.cc: glslang's SPIR-V generator (libSPIRV.a, with SPIRV-Tools)
                PRIVATE_DEPS glslang::SPIRV glslang::glslang-default-resource-limits)
