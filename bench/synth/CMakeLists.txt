add_executable(bench_synth synth_bench.cpp)
target_link_libraries(bench_synth PRIVATE recto::synth)
recto_target_defaults(bench_synth)
