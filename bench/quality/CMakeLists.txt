# Issue 6's speed figure on a folio written by `recto-cli synth` (README.md).
add_executable(bench_quality quality_bench.cpp)
target_link_libraries(bench_quality PRIVATE recto::quality recto::reconstruct)
recto_target_defaults(bench_quality)
