# Benchmark helpers; built with the project, run only by bench/run (never by ctest).
add_executable(fiatlux_bench_floor floor.cc)
target_link_libraries(fiatlux_bench_floor PRIVATE fiatlux_check fiatlux_harness fiatlux_probes)
fiatlux_compile_options(fiatlux_bench_floor)
