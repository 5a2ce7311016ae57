# bench_dense: denseStereo with the true cameras of a synthetic folio, per-stage times, peak
# memory and accuracy against the true sheet (tests/reconstruct/dense_truth.h).
add_executable(bench_dense dense_bench.cpp)
target_include_directories(bench_dense PRIVATE ${PROJECT_SOURCE_DIR}/tests/reconstruct)
target_link_libraries(bench_dense PRIVATE recto::reconstruct)
recto_target_defaults(bench_dense)
