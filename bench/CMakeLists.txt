# Benchmark helpers; built with the project, run only by bench/run (never by ctest).
add_executable(fiatlux_bench_floor floor.cc)
target_link_libraries(fiatlux_bench_floor PRIVATE fiatlux_check fiatlux_harness fiatlux_probes)
fiatlux_compile_options(fiatlux_bench_floor)
# Writes the piglit shader_test equivalent to the point probes (bench/piglit_vs_check.sh).
add_executable(fiatlux_bench_piglit piglit_test.cc)
target_link_libraries(fiatlux_bench_piglit PRIVATE fiatlux_check fiatlux_harness fiatlux_probes)
fiatlux_compile_options(fiatlux_bench_piglit)
